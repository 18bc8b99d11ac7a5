#include "sim/io/network_load_options.h"

namespace loopscope {

namespace {
struct NamedScale {
  const char* name;
  double scale;
};
constexpr NamedScale kTimeUnits[] = {{"min", 60.0}, {"h", 3600.0}, {"0.01h", 36.0}, {"s", 1.0}};
constexpr NamedScale kLengthUnits[] = {
    {"m", 1.0}, {"km", 1000.0}, {"ft", 0.3048}, {"mi", 1609.344}};

template <size_t N>
bool find_scale(const NamedScale (&units)[N], const std::string& name, double* out) {
  for (const NamedScale& u : units) {
    if (name == u.name) {
      *out = u.scale;
      return true;
    }
  }
  return false;
}
}  // namespace

Status parse_tntp_time_unit(const std::string& name, TntpUnits* units) {
  if (find_scale(kTimeUnits, name, &units->seconds_per_time)) return Status::Ok();
  return Status::InvalidArgument("TNTP time unit: '" + name + "' is not one of min, h, 0.01h, s");
}

Status parse_tntp_length_unit(const std::string& name, TntpUnits* units) {
  if (find_scale(kLengthUnits, name, &units->metres_per_length)) return Status::Ok();
  return Status::InvalidArgument("TNTP length unit: '" + name + "' is not one of m, km, ft, mi");
}

Status parse_tntp_coordinate_unit(const std::string& name, TntpUnits* units) {
  units->geographic = name == "deg";
  if (units->geographic) {
    units->metres_per_coordinate = 1.0;
    return Status::Ok();
  }
  if (find_scale(kLengthUnits, name, &units->metres_per_coordinate)) return Status::Ok();
  return Status::InvalidArgument("TNTP coordinate unit: '" + name +
                                 "' is not one of m, km, ft, mi, deg");
}

}  // namespace loopscope
