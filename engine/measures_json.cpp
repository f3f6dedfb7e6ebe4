#include "engine/measures_json.hpp"

#include <cmath>

namespace uam {

using json = nlohmann::json;

json finite_or_string(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

json measures_json(const MotionMeasures& m) {
  json vertices = json::array();
  for (const auto& v : m.vertices)
    vertices.push_back({{"arc_length", v.arc_length},
                        {"peak_speed", v.peak_speed},
                        {"min_curvature", finite_or_string(v.min_curvature)},
                        {"max_curvature", finite_or_string(v.max_curvature)},
                        {"cusps", v.cusps},
                        {"cusp_times", v.cusp_times}});
  return {{"analytic_derivatives", m.analytic},
          {"local_acceleration_mean_norm", m.accel_mean_norm},
          {"local_acceleration_deviation_max", m.accel_deviation_max},
          {"local_acceleration_deviation_integral", m.accel_deviation_integral},
          {"unsteadiness_max", finite_or_string(m.unsteadiness_max)},
          {"unsteadiness_integral", finite_or_string(m.unsteadiness_integral)},
          {"vertices", vertices},
          {"min_signed_volume", m.min_signed_volume},
          {"max_signed_volume", m.max_signed_volume},
          {"volume_sign_changes", m.volume_sign_changes},
          {"volume_zero_touches", m.volume_zero_touches},
          {"rigidity_deviation", m.rigidity_deviation},
          {"similarity_deviation", m.similarity_deviation}};
}

}  // namespace uam
