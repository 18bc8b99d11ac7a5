#pragma once
// What the network file readers and writers (sim/io/graphml.h, sim/io/network_json.h) share:
// where a byte of the text is, the name a network gets when its file gives none, values
// quoted for messages, reading a file under the size limit and the check before a save.
// Internal to sim/io.

#include <cstddef>
#include <string>
#include <string_view>

#include "sim/base/status.h"
#include "sim/network.h"

namespace loopscope::network_text {

// The text without a leading UTF-8 byte order mark.
std::string_view strip_bom(std::string_view text);
bool is_space(char c);
// Whether `text` is UTF-8 by RFC 3629 (no overlong forms, no surrogates), as JSON strings
// must be: nlohmann refuses anything else, and json_text would replace such bytes.
bool is_utf8(std::string_view text);
size_t first_non_space(std::string_view text);

// 1-based line of a byte offset.
int line_at(std::string_view text, size_t offset);
// The line a parser's error offset names: parsers report "unexpected end" one past the last
// byte, and the last line is meant then, not the empty one after the final newline.
int error_line(std::string_view text, size_t offset);
// "name:line: ", how every message about a file starts.
std::string where(const std::string& name, int line);

// The network's name when the file gives none: "dir/paper86.graphml" -> "paper86".
std::string stem(const std::string& name);
// A value from the input, quoted for a message; a long one is cut so a message stays a line.
std::string quote_value(std::string_view value);
// A double for a message: the shortest form that reads back ("0.1", "1e+15"), "nan" for NaN.
std::string message_number(double value);
// A limit such as 1e9 as the integer it is: "1000000000".
std::string limit_text(double limit);

// Reads a network file of at most limits::kMaxNetworkFileBytes.
Status read_network_file(const std::string& path, std::string* out);
// A writer refuses what check_network refuses: "cannot write <path>: invalid network: ...".
Status check_for_save(const Network& network, const std::string& path);

}  // namespace loopscope::network_text
