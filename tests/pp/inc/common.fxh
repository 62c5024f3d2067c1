float common_value;
