#include "cli/network_load_flags.h"

namespace loopscope {

void add_network_load_flags(CLI::App* cmd, NetworkLoadFlags* f) {
  cmd->add_option("--tntp-time-unit", f->tntp_time_unit,
                  "TNTP free_flow_time unit: min (default), h, 0.01h, s")
      ->check(CLI::IsMember({"min", "h", "0.01h", "s"}));
  cmd->add_option("--tntp-length-unit", f->tntp_length_unit,
                  "TNTP link length unit: m (default), km, ft, mi")
      ->check(CLI::IsMember({"m", "km", "ft", "mi"}));
  cmd->add_option("--tntp-coordinate-unit", f->tntp_coordinate_unit,
                  "TNTP node x, y unit: m (default), km, ft, mi, or deg (longitude, latitude)")
      ->check(CLI::IsMember({"m", "km", "ft", "mi", "deg"}));
}

Status network_load_options(const NetworkLoadFlags& f, NetworkLoadOptions* out) {
  if (Status s = parse_tntp_time_unit(f.tntp_time_unit, &out->tntp); !s.ok()) {
    return s.prefixed("--tntp-time-unit: ");
  }
  if (Status s = parse_tntp_length_unit(f.tntp_length_unit, &out->tntp); !s.ok()) {
    return s.prefixed("--tntp-length-unit: ");
  }
  if (Status s = parse_tntp_coordinate_unit(f.tntp_coordinate_unit, &out->tntp); !s.ok()) {
    return s.prefixed("--tntp-coordinate-unit: ");
  }
  return Status::Ok();
}

}  // namespace loopscope
