#include "comparison/polyuam.hpp"

#include <string>

#include "solver/solve.hpp"

namespace uam {
namespace {

template <int D>
class Polyuam final : public AnyMotion<D> {
 public:
  explicit Polyuam(std::vector<ClosedFormMotion<D>> uams) : uams_(std::move(uams)) {}
  std::string name() const override { return "polyuam"; }
  std::vector<double> knots() const override {
    std::vector<double> k;
    const std::size_t spans = uams_.size() + 1;
    for (std::size_t i = 0; i <= spans; ++i)
      k.push_back(static_cast<double>(i) / static_cast<double>(spans));
    return k;
  }
  Hom<D> piece_pose(int piece, double t) const override {
    const int last = static_cast<int>(uams_.size());  // index of the last span
    const double s = static_cast<double>(last + 1) * t - piece;
    if (piece == 0) return uams_.front().pose(0.5 * s);
    if (piece == last) return uams_.back().pose(0.5 + 0.5 * s);
    return (1.0 - s) * uams_[piece - 1].pose(0.5 + 0.5 * s) + s * uams_[piece].pose(0.5 * s);
  }

 private:
  std::vector<ClosedFormMotion<D>> uams_;
};

}  // namespace

template <int D>
Result<std::shared_ptr<const AnyMotion<D>>> make_polyuam(const std::vector<Vertices<D>>& poses) {
  if (poses.size() < 4) return Failure{Reason::kInvalidInput, "polyuam needs at least 4 poses"};
  std::vector<ClosedFormMotion<D>> uams;
  for (std::size_t i = 0; i + 2 < poses.size(); ++i) {
    auto m = solve_closed_form<D>(Method::kUamMid, {poses[i], poses[i + 1], poses[i + 2]});
    if (!m)
      return Failure{m.failure().reason, "polyuam: UAM through P" + std::to_string(i) + ", P" +
                                             std::to_string(i + 1) + ", P" + std::to_string(i + 2) +
                                             ": " + m.failure().message};
    uams.push_back(std::move(m.value()));
  }
  return std::shared_ptr<const AnyMotion<D>>(std::make_shared<Polyuam<D>>(std::move(uams)));
}

template Result<std::shared_ptr<const AnyMotion<2>>> make_polyuam<2>(
    const std::vector<Vertices<2>>&);
template Result<std::shared_ptr<const AnyMotion<3>>> make_polyuam<3>(
    const std::vector<Vertices<3>>&);

}  // namespace uam
