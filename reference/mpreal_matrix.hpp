// MPFR matrices for the high-precision references (high_precision.cpp, high_precision_order_n.cpp):
// the precision scope, conversions, norms, the frame of a pose and the exponential, each formed
// at the working precision.
#pragma once

#include <mpreal.h>

#include <Eigen/Core>
#include <unsupported/Eigen/MPRealSupport>

#include "reference/matfun.hpp"

namespace uam::reference::mp {

using Real = mpfr::mpreal;
using MatR = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;
using VecR = Eigen::Matrix<Real, Eigen::Dynamic, 1>;

// MPFR's default precision is per thread; every mpreal made inside the scope has `bits`.
class PrecisionScope {
 public:
  explicit PrecisionScope(int bits) : previous_(mpfr::mpreal::get_default_prec()) {
    mpfr::mpreal::set_default_prec(bits);
  }
  ~PrecisionScope() { mpfr::mpreal::set_default_prec(previous_); }
  PrecisionScope(const PrecisionScope&) = delete;
  PrecisionScope& operator=(const PrecisionScope&) = delete;

 private:
  mpfr_prec_t previous_;
};

MatR to_real(const DynamicMatrix& m);
Eigen::VectorXd to_double(const VecR& m);
DynamicMatrix to_double(const MatR& m);
Real max_abs(const MatR& m);
/// The largest magnitude, NaN if any entry is NaN (std::max would drop it).
Real inf_norm(const VecR& r);
/// Frame [[p1 - p0, ..., p0], [0, 1]] with the differences formed at the working precision.
MatR frame_of(const DynamicMatrix& p);
/// The vertices of the frame f (n x (n+1)), rounded to double.
DynamicMatrix vertices_of(const MatR& f);
/// exp(X) by Taylor's series on X / 2^s with ||X / 2^s||_1 <= 2^-8, summed until a term is
/// below the working epsilon, then squared s times: every step exact to the working precision,
/// no eigen-decomposition (so confluent spectra and Jordan blocks need no care).
MatR exponential(const MatR& x);

}  // namespace uam::reference::mp
