#pragma once
// Numbers as text, in one place: the shortest decimal that reads back to the same double
// (std::to_chars), laid out for JSON or for CSV and messages, and fixed-point for tables
// meant for people. Locale-independent, so the same double is the same bytes everywhere.

#include <string>

namespace loopscope {

// JSON: the shortest round-trip digits in nlohmann-json's layout, so files keep their shape:
// "2.0" for integral values, "0.001", "1e-05", "1.5e+20" (positional from 1e-4 to 1e15),
// "null" for a value that is not finite (JSON has no inf or NaN).
void append_json_number(std::string* out, double value);
std::string json_number(double value);

// CSV and messages: std::to_chars's shortest form ("2", "0.5", "1e+20"); "" for NaN;
// "inf" / "-inf" for infinities.
std::string shortest_number(double value);

// Fixed-point with `decimals` digits (tables meant for people); "" for NaN; "-0.0" is
// written "0.0".
std::string fixed_number(double value, int decimals);

}  // namespace loopscope
