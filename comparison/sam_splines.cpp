#include "comparison/sam_splines.hpp"

#include <string>

#include "solver/solve.hpp"

namespace uam {
namespace {

template <int D>
using Ptr = std::shared_ptr<const AnyMotion<D>>;

// The SAM from frame a to frame b.
template <int D>
Result<ClosedFormMotion<D>> sam_between(const Hom<D>& a, const Hom<D>& b) {
  return unchecked_sam<D>(vertices_of<D>(a), vertices_of<D>(b));
}

template <int D>
Result<Hom<D>> sam_at(const Hom<D>& a, double t, const Hom<D>& b) {
  const auto m = sam_between<D>(a, b);
  if (!m) return m.failure();
  return m->pose(t);
}

// A failure inside a construction, named by the step that met it. The input poses were
// checked first (frames_of), so a degenerate pose here is a frame the construction made: its
// compositions of frames of very different sizes lost their digits, which is ill-conditioning,
// not a degenerate input.
template <int D>
Failure named(const Failure& f, const std::string& what) {
  if (f.reason == Reason::kDegeneratePose)
    return Failure{Reason::kIllConditioned,
                   what + ": a frame this construction made is numerically degenerate (" +
                       f.message + "); the given poses are not"};
  return Failure{f.reason, what + ": " + f.message};
}

// One quadratic SAM Bezier span: SAM(AL(s), s, LB(s)).
template <int D>
struct BezierSpan {
  ClosedFormMotion<D> first, second;  // SAM(FA, ., FB) and SAM(FB, ., FC)
  Result<Hom<D>> at(double s) const { return sam_at<D>(first.pose(s), s, second.pose(s)); }
};

template <int D>
class Bisam final : public AnyMotion<D> {
 public:
  Bisam(BezierSpan<D> left, BezierSpan<D> right) : left_(left), right_(right) {}
  std::string name() const override { return "bisam"; }
  std::vector<double> knots() const override { return {0.0, 0.5, 1.0}; }
  Hom<D> piece_pose(int piece, double t) const override {
    const auto f = piece == 0 ? left_.at(2.0 * t) : right_.at(2.0 * t - 1.0);
    // Between the checked sample times the inner SAM is assumed to exist (see the header).
    return f ? *f : Hom<D>::Constant(std::nan(""));
  }

 private:
  BezierSpan<D> left_, right_;
};

template <int D>
class Polysam final : public AnyMotion<D> {
 public:
  Polysam(std::string name, std::vector<ClosedFormMotion<D>> spans)
      : name_(std::move(name)), spans_(std::move(spans)) {}
  std::string name() const override { return name_; }
  std::vector<double> knots() const override {
    std::vector<double> k;
    const double n = static_cast<double>(spans_.size());
    for (std::size_t i = 0; i <= spans_.size(); ++i) k.push_back(static_cast<double>(i) / n);
    return k;
  }
  Hom<D> piece_pose(int piece, double t) const override {
    const double n = static_cast<double>(spans_.size());
    return spans_[piece].pose(n * t - piece);
  }
  std::optional<MotionState<D>> analytic_state(double t) const override {
    const int piece = this->piece_of(t);
    const double n = static_cast<double>(spans_.size());
    MotionState<D> s = spans_[piece].state(n * t - piece);
    s.velocity *= n;
    s.acceleration *= n * n;
    return s;
  }

 private:
  std::string name_;
  std::vector<ClosedFormMotion<D>> spans_;
};

template <int D>
Result<std::vector<Hom<D>>> frames_of(const std::vector<Vertices<D>>& poses) {
  std::vector<Hom<D>> f;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    std::string name = "P";  // (built in steps: GCC 12 warns falsely on "P" + to_string)
    name += std::to_string(i);
    const auto fi = world_from_local<D>(poses[i], name);
    if (!fi) return fi.failure();
    f.push_back(*fi);
  }
  return f;
}

template <int D>
Result<Ptr<D>> polysam_through(const std::string& name, const std::vector<Hom<D>>& f) {
  std::vector<ClosedFormMotion<D>> spans;
  for (std::size_t i = 0; i + 1 < f.size(); ++i) {
    auto m = sam_between<D>(f[i], f[i + 1]);
    if (!m)
      return named<D>(m.failure(), "SAM P" + std::to_string(i) + " -> P" + std::to_string(i + 1));
    spans.push_back(std::move(m.value()));
  }
  return Ptr<D>(std::make_shared<Polysam<D>>(name, std::move(spans)));
}

// Neville's scheme with SAMs: the pose at x of the polynomial through frames f at nodes x_i.
template <int D>
Result<Hom<D>> sam_neville(std::vector<Hom<D>> f, const std::vector<double>& x, double at) {
  for (std::size_t level = 1; level < f.size(); ++level)
    for (std::size_t i = 0; i + level < x.size(); ++i) {
      const double s = (at - x[i]) / (x[i + level] - x[i]);
      const auto p = sam_at<D>(f[i], s, f[i + 1]);
      if (!p) return p.failure();
      f[i] = *p;
    }
  return f[0];
}

}  // namespace

template <int D>
Result<Ptr<D>> make_bisam(const Vertices<D>& pa, const Vertices<D>& pb, const Vertices<D>& pc) {
  const auto f = frames_of<D>({pa, pb, pc});
  if (!f) return f.failure();
  const Hom<D>&fa = (*f)[0], &fb = (*f)[1], &fc = (*f)[2];
  const auto ab = sam_between<D>(fa, fb);
  if (!ab) return named<D>(ab.failure(), "bisam: SAM(FA, FB)");
  const auto cb = sam_between<D>(fc, fb);
  if (!cb) return named<D>(cb.failure(), "bisam: SAM(FC, FB)");
  // leftControl(FA, FB, FC) = SAM(FA, 0.75, FB) moved by SAM(FC, 0.25, FB) FC^-1.
  const Hom<D> fl = cb->pose(0.25) * fc.inverse() * ab->pose(0.75);
  const Hom<D> fr = ab->pose(0.25) * fa.inverse() * cb->pose(0.75);
  if (!fl.allFinite() || !fr.allFinite())
    return Failure{Reason::kIllConditioned,
                   "bisam: its control frames FL, FR (products of the poses' frames and their "
                   "inverses) overflow double precision"};
  const auto al = sam_between<D>(fa, fl);
  if (!al) return named<D>(al.failure(), "bisam: SAM(FA, FL)");
  const auto lb = sam_between<D>(fl, fb);
  if (!lb) return named<D>(lb.failure(), "bisam: SAM(FL, FB)");
  const auto br = sam_between<D>(fb, fr);
  if (!br) return named<D>(br.failure(), "bisam: SAM(FB, FR)");
  const auto rc = sam_between<D>(fr, fc);
  if (!rc) return named<D>(rc.failure(), "bisam: SAM(FR, FC)");
  const BezierSpan<D> left{*al, *lb}, right{*br, *rc};
  for (int i = 0; i <= kBisamExistenceSamples; ++i) {
    const double s = static_cast<double>(i) / kBisamExistenceSamples;
    if (const auto l = left.at(s); !l)
      return named<D>(l.failure(), "bisam: inner SAM at t = " + std::to_string(s / 2));
    if (const auto r = right.at(s); !r)
      return named<D>(r.failure(), "bisam: inner SAM at t = " + std::to_string(0.5 + s / 2));
  }
  return Ptr<D>(std::make_shared<Bisam<D>>(left, right));
}

template <int D>
Result<Ptr<D>> make_polysam(const std::vector<Vertices<D>>& poses) {
  if (poses.size() < 2) return Failure{Reason::kInvalidInput, "polysam needs at least 2 poses"};
  const auto f = frames_of<D>(poses);
  if (!f) return f.failure();
  return polysam_through<D>("polysam", *f);
}

template <int D>
Result<Ptr<D>> make_polysam_four_point(const std::vector<Vertices<D>>& poses, int rounds) {
  if (poses.size() < 2)
    return Failure{Reason::kInvalidInput, "polysam-four-point needs at least 2 poses"};
  auto f = frames_of<D>(poses);
  if (!f) return f.failure();
  std::vector<Hom<D>> cur = *f;
  for (int r = 0; r < rounds && cur.size() >= 3; ++r) {
    std::vector<Hom<D>> next;
    const std::size_t n = cur.size();
    for (std::size_t i = 0; i + 1 < n; ++i) {
      next.push_back(cur[i]);
      // The cubic through i-1 .. i+2 at the middle of span i; quadratic at the ends.
      const std::size_t lo = i == 0 ? 0 : i - 1, hi = std::min(n - 1, i + 2);
      std::vector<Hom<D>> nodes(cur.begin() + lo, cur.begin() + hi + 1);
      std::vector<double> x;
      for (std::size_t k = lo; k <= hi; ++k) x.push_back(static_cast<double>(k));
      const auto mid = sam_neville<D>(nodes, x, static_cast<double>(i) + 0.5);
      if (!mid)
        return named<D>(mid.failure(), "polysam-four-point: round " + std::to_string(r + 1) +
                                           ", span " + std::to_string(i));
      next.push_back(*mid);
    }
    next.push_back(cur.back());
    cur = std::move(next);
  }
  return polysam_through<D>("polysam-four-point", cur);
}

#define UAM_INSTANTIATE(D)                                                      \
  template Result<Ptr<D>> make_bisam<D>(const Vertices<D>&, const Vertices<D>&, \
                                        const Vertices<D>&);                    \
  template Result<Ptr<D>> make_polysam<D>(const std::vector<Vertices<D>>&);     \
  template Result<Ptr<D>> make_polysam_four_point<D>(const std::vector<Vertices<D>>&, int);
UAM_INSTANTIATE(2)
UAM_INSTANTIATE(3)
#undef UAM_INSTANTIATE

}  // namespace uam
