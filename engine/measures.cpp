// uam::measure and uam::measures_to_json (include/uam/measures.hpp) over analysis/measures.hpp.
#include "analysis/measures.hpp"

#include <uam/measures.hpp>

#include "engine/measures_json.hpp"
#include "engine/motion_model.hpp"

namespace uam {

Result<MotionMeasures> measure(const SolvedMotion& motion, int samples_per_piece) {
  if (samples_per_piece < 1)
    return Failure{Reason::kInvalidInput, "the measures need at least 1 sample per piece"};
  if (const auto* m2 = dynamic_cast<const detail::FixedModel<2>*>(&motion.model()))
    return measure_motion<2>(m2->motion(), samples_per_piece);
  if (const auto* m3 = dynamic_cast<const detail::FixedModel<3>*>(&motion.model()))
    return measure_motion<3>(m3->motion(), samples_per_piece);
  return Failure{Reason::kInvalidInput,
                 "the measures take a motion of the closed-form solver, in 2D or 3D"};
}

std::string measures_to_json(const MotionMeasures& measures) {
  return measures_json(measures).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace uam
