#pragma once
float quad_value;
