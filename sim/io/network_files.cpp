#include "sim/io/network_files.h"

#include <string_view>

#include "sim/io/network_json.h"
#include "sim/io/network_text.h"
#include "sim/io/tntp.h"

namespace loopscope {

Status load_network(const std::string& path, Network* out, const NetworkLoadOptions& options) {
  if (is_tntp_network_path(path)) return load_tntp_network(path, options.tntp, out);
  std::string text;
  if (Status s = network_text::read_network_file(path, &text); !s.ok()) return s;
  const std::string_view body = network_text::strip_bom(text);
  const size_t start = network_text::first_non_space(body);
  if (start < body.size() && body[start] == '<') return parse_graphml(body, path, out, options);
  if (start < body.size() && body[start] == '{') return parse_network_json(body, path, out);
  return Status::Corrupt(network_text::where(path, network_text::line_at(body, start)) +
                         "unknown network format: expected GraphML (starting with '<') or JSON "
                         "(starting with '{')" +
                         (start == body.size() ? ", the file is empty" : ""));
}

}  // namespace loopscope
