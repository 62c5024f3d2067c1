float mixed_case;
