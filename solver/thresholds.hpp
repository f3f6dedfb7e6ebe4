// Every numerical threshold of the solver, with the reason for its value.
#pragma once

#include <array>
#include <limits>

namespace uam::thresholds {

inline constexpr double kEps = std::numeric_limits<double>::epsilon();

/// A pose is degenerate when its normalised volume |det(e_1..e_D)| / prod |e_i| (the sine of
/// the angle between the edges in 2D) is below this. The relative motion F0^-1 F1 amplifies
/// relative input rounding by about 1 / (normalised volume); below 1e-10 fewer than six
/// significant digits of the motion would survive, so no answer could be trusted.
inline constexpr double kDegeneratePose = 1e-10;

/// An eigenvalue closer than this (relative to max(1, |z|)) to a branch cut is treated as on it:
/// G1 and c carry the rounding of the input poses (a few eps times the frames' condition), so
/// a half turn given in any frame but the standard one lands at -1 +- 1e-16 i, and which side of
/// the cut it falls on is an accident of rounding. 1e3 eps leaves room for frames with
/// condition numbers up to ~100 and is far below the 1e-6 of golden/README.md's near-boundary.
inline constexpr double kCutRounding = 1e3 * kEps;

/// Two eigenvalues are evaluated as one cluster (by a Taylor series about a common centre)
/// when they are closer than this fraction of the convergence radius of the function there.
/// Beyond it the Newton quotient (f(a) - f(b)) / (a - b) loses at most log10(1 / 0.25) digits
/// per level; within it the series' convergence ratio stays below the limit below.
inline constexpr double kClusterFraction = 0.25;

/// A group of nodes too wide for one series is regrouped at a quarter of the fraction, down to
/// this: nodes within 1e-4 of the radius (far closer than any Newton quotient can take without
/// losing digits) always share a series, whose ratio there is tiny.
inline constexpr double kMinClusterFraction = 1e-4;

/// Largest admitted ratio (distance of a node from the Taylor centre) / (convergence radius).
/// At 1/2, 53 terms reach double precision; a cluster spread wider is split into Newton quotients.
inline constexpr double kMaxSeriesRatio = 0.5;

/// Eigenvalues closer than this fraction of |M| (max |entry|) are tried as one multiple
/// eigenvalue (merged_clusters, spectrum.hpp): rounding scatters an m-fold eigenvalue of a
/// nearly defective M by up to ~(eps)^(1/m) |M| (1.5e-8 at m = 2, 6e-6 at m = 3); 1e-3 leaves a
/// margin of 100 over the widest, and the merge is kept only where it lowers the residual.
inline constexpr double kMergeSpread = 1e-3;

/// A merge is kept when its node product is at most kMergeFactor times the original's, or
/// within kMergeRounding eps |M| times the sizes of the other factors: M's own rounding (a few
/// eps times the frames' condition, as for kCutRounding), which a rounded Jordan block's
/// product reaches and a distinct pair d apart (product ~d^2 |M|^(n-2)) does not.
inline constexpr double kMergeFactor = 4.0;
inline constexpr double kMergeRounding = 1e3;

/// Upper bound on Taylor terms for a divided difference; enough for kMaxSeriesRatio.
inline constexpr int kMaxTaylorOrder = 64;

/// A generator's eigenvalues and its corner 0 are also taken by the series about 0 (in the power
/// basis, matrix_function.hpp) when they are not one cluster by kClusterFraction but lie within
/// this fraction of the radius of the series about 0 that the kernel itself centres there: for
/// cosh(t sqrt u) and sinh(t sqrt u) / sqrt u that is |t^2 u| <= 1 (radius 64 / t^2), where the
/// series' terms fall from the first, so summing them loses nothing to cancellation (a shear
/// with a uniform scaling: a multiple eigenvalue away from 0, whose own series about itself
/// costs a Taylor expansion of sqrt and exp).
inline constexpr double kZeroSeriesRatio = 1.0 / 64.0;

/// Entire kernels cosh(t sqrt u), sinh(t sqrt u)/sqrt u are expanded about u = 0 while
/// |t^2 u| stays below this: their series terms peak near 45 times the result, losing < 2 digits.
inline constexpr double kEntireSeriesAtZero = 32.0;

// The eigenvector path of solving and evaluation (eigen_basis.hpp) rounds like eps kappa(Q)^2
// of the generator's linear block (f(M) = Q f(Lambda) Q^-1, |f(Lambda)| <= kappa |f(M)|), with
// kappa(Q) = |Q| |Q^-1| in the infinity norm of the unit-column eigenvector matrix (entries
// measured as |re| + |im|). It is used only where kappa(Q) <= kMaxBasisCondition, so that the
// bound stays near 512 eps = 1.1e-13 of the poses' scale, the bar of the high-precision tests
// (observed: <= 9.4e-15 on their ~2950 generic motions, the worst a 3D conjugate pair
// 0.044 apart with kappa 39, 42 eps at t = 1); the divided-difference path is used
// everywhere else (Jordan blocks, nearly equal eigenvalues of a non-normal block). Only the
// linear block's eigenvectors enter, so an eigenvalue near the homogeneous 1 costs nothing.
inline constexpr double kMaxBasisCondition = 64.0;
// The eigenvector path also carries the frames' own conditioning into the world vertices (a
// nearly flat pose makes G1, c and K large in the directions the frame then shrinks): it is
// used only when every frame involved has cond_F(E) = |E|_F |E^-1|_F <= kMaxFastFrameCondition,
// so flat and needle-like poses keep the divided-difference path and its measured accuracy
// (the stress test's near-degenerate family, docs/reliability.md). At 1e3 (1e2 before the
// linear-block basis) the stress run of 10^6 configurations and the high-precision tests give
// the same worst errors as at 1e2, and every generic 2D benchmark input takes the fast path.
inline constexpr double kMaxFastFrameCondition = 1e3;
// The pencil path for a nearly flat first pose (pencil_motion.hpp) is tried when cond_F(E0)
// exceeds kFlatFirstPose (below it the divided differences keep their eps / h accuracy: the
// stress runs' failures began at cond ~1e7), and accepted when it reproduces both poses within
// kPencilBoundary eps cond_F(E0) of their size: the accuracy that conditioning allows.
inline constexpr double kFlatFirstPose = 1e4;
// A later pose is a base of its own (ClosedFormMotion::evaluate_late_times_from, docs/math.md
// "Evaluating from the nearer pose") where the first pose's vertices are more than this many
// times larger than its: F0 A(t) meets pose k to about eps |F0| / |Fk| of pose k's own size per
// unit conditioning, so below 1e3 every pose keeps 1e3 eps ~ 2e-13 of its own scale (inside
// the 1e-12 per unit conditioning the project holds it to), and the motion keeps the one
// evaluator whose accuracy the stress and high-precision runs measured. Above it the other
// evaluators cost the later pose no digits (measured: 1e-16 of its scale at ratio 1e44).
inline constexpr double kNearerPoseScaleRatio = 1e3;
inline constexpr double kPencilBoundary = 64.0;
// Its eigenvectors X may be far from orthogonal: a flat P0 whose flat direction turns gives a
// complex pair of size ~1/sqrt(h) whose eigenvectors both lie near that direction (kappa(X)
// ~1e4 at h = 4e-8). Each column is formed from F1 where its eigenvalue is large, so the error
// is ~kappa(X) eps of the poses' size (2e-10 at the bar below), far inside eps cond_F(E0).
inline constexpr double kMaxPencilBasisCondition = 1e6;
// Newton steps that polish an eigenvalue of the pencil (F1, F0) on its characteristic
// polynomial, each kept only if it lowers |p|: from the double eigenvalue the error is squared
// per step, so two or three reach rounding; eight bound the loop near a multiple root, where
// convergence is linear.
inline constexpr int kPencilNewtonSteps = 8;

// Every solve checks its motion against its own poses (solve.hpp), by the residual
// max_i |P(t_i) - P_i| / scale at t_i = 0, (1/2,) 1 (scale: configuration_scale, pose.hpp).
// A motion within kPoseResidual eps is returned at once: the poses are known to eps of that
// scale, and the matrix functions and their evaluation add tens to hundreds of eps on
// well-shaped poses (the stress run's well-conditioned family: ~1e2 eps observed). 1e3 eps =
// 2.2e-13 is far below the misses this check exists for (1e-9, a sqrt(eps) loss across a
// cluster of eigenvalues, up to 1e15).
inline constexpr double kPoseResidual = 1e3;
// Beyond it the motion is solved again in the rigid frame of the first pose, and the closer of
// the two is returned if within kConditionedResidual eps kappa, kappa the largest cond_F(E) of
// the poses' edge matrices (at least 1): forming G1 = F0^-1 F1 (or c, Gm) amplifies the
// poses' rounding by up to kappa, and the stress run's nearly flat poses (normalised volume h,
// kappa ~ 2 / h) are reproduced within ~7e2 eps kappa. Beyond both: ill-conditioned.
inline constexpr double kConditionedResidual = 1e4;
// Whatever the conditioning, no motion is returned that misses its poses by more than this
// fraction of their scale: beyond it fewer than six digits of the poses survive (as below
// kDegeneratePose), and the answer is ill-conditioned, with its residual, instead.
inline constexpr double kMaxPoseResidual = 1e-6;
// A motion that overflows at its poses is invalid input when the poses' edges differ in length
// by more than this ratio (their relative motions then carry entries beyond the square root of the
// largest double, whose products overflow), and ill-conditioned otherwise.
inline constexpr double kRangeSizeRatio = 1e100;

// A computed eigenvector is accepted when |X v - lambda v| <= kBasisResidual eps |X| |v|.
inline constexpr double kBasisResidual = 64.0;

// --- Series and exponential forms of the scalar kernels (hyperbolic.hpp, kernels.cpp) ---
// Up to this |z| (L1 size) (cosh z - 1) / z^2 and (sinh z / z - 1) / z^2 are summed as series:
// their terms z^2j / (2j + 2)! fall below eps of the first by j = kHyperbolicSeriesTerms = 12,
// and the direct forms cancel one digit at |z| = 2 and all of them as z -> 0.
inline constexpr double kHyperbolicSeriesReach = 2.0;
inline constexpr int kHyperbolicSeriesTerms = 12;
// Beyond this Re w, sinh(w / 2) and sinh(a w) are formed from e^-w: no overflow, and
// 1 - e^-w is free of cancellation (e^-64 ~ 1.6e-28, far below eps).
inline constexpr double kHyperbolicExponentialForm = 64.0;
// Beyond this |Re(a w)|, e^(-2 |a w|) < 1e-17 and sinh(a w) = (e^(a w) - e^(-a w)) / 2 loses
// nothing to cancellation (the sinh ratio kernel of the midpoint forms).
inline constexpr double kRatioExponentForm = 20.0;
// Below this |u| max(a^2, b^2), the sinh ratio sinh(a sqrt u) / sinh(b sqrt u) is its 12-term
// series about 0: the next term is below (1e-2)^12 / 24! of the first, and the direct form
// would cancel in 1 - e^(-2 b w).
inline constexpr double kRatioSeriesReach = 1e-2;
// The exp kernel's cluster radius is this over |t|: a Taylor series of exp(t z) about a cluster
// centre then needs |t (z - c)| <= 4, a few tens of terms for eps.
inline constexpr double kExpSeriesReach = 4.0;
// The arccosh^2 kernel expands about 1 itself when the cluster mean is within this of 1 (or
// within twice its spread): there the series about 1 (radius 2, to the branch point -1)
// converges at least as fast as one about the mean, whose coefficients sqrt(z - 1) makes
// singular at 1.
inline constexpr double kAcoshCentreAtOne = 0.5;

// --- Divided differences and spectra (divided_differences.cpp, spectrum.cpp) ---
// Offsets d^j and coefficients c^-j of a series of `order` terms about a centre of radius 2^e
// stay within 2^(|e| order); below 2^900 (1e271) they are summed in plain units, beyond it in
// units of the cluster's radius (powers of two: the sums agree where both are in range).
inline constexpr int kSeriesRangeExponent = 900;
// The deflation of a 3x3 eigenvalue accepts a refined eigenvector when |(X - mu) v| <= this eps
// |X|: a few roundings of the product.
inline constexpr double kDeflationResidual = 8.0;
// Deflation pays when a root of the cubic is isolated: its distance to the other two, relative
// to the spectrum (not to the entries, which a non-normal matrix may have far larger), at least
// this; near a multiple eigenvalue the Newton form on close nodes is the more accurate.
inline constexpr double kIsolatedRoot = 1e-2;

// Key times (key_times.hpp). C(t) and S(t) of any matrix by Taylor series on an argument of
// norm y at most 1 after halvings of t, to the fewest terms whose first omitted term
// (cosh_sinh_series.cpp) is below kKeyTimeSeriesTail: 1e-20, ~1e-4 eps, so that the truncation
// stays far below the series' rounding (10 terms at y = 1); at most kKeyTimeTaylorTerms (the
// storage; y <= 1 never needs more), and at most 60 halvings (norms up to 4^60 ~ 1e36, far
// beyond any motion within double range).
inline constexpr double kKeyTimeSeriesTail = 1e-20;
inline constexpr int kKeyTimeTaylorTerms = 12;
inline constexpr int kKeyTimeMaxDoublings = 60;
// Newton's method has converged when max |F(K)| is within this many eps of the poses' relative
// motions: F is computed to tens of eps of them (the doublings add a few eps each), and the
// solution is then checked at the poses through the closed-form evaluation.
inline constexpr double kKeyTimeNewtonTolerance = 256.0;
// Or when its update is within this many eps of K: for a large K the evaluation of F rounds
// above the tolerance above, and Newton's method then stops at that rounding.
inline constexpr double kKeyTimeUpdateTolerance = 64.0;
// Newton steps on F evaluated by the closed form, after the series' Newton has converged, while
// the motion misses its poses by more than kPoseResidual eps: one or two correct the
// difference in rounding between the two evaluations.
inline constexpr int kKeyTimePolishSteps = 2;
// From a K built on the spectrum (its translation column 0, found by the first step) up to this
// many.
inline constexpr int kKeyTimeSpectrumPolishSteps = 8;
// Newton steps per continuation step: from a secant predictor it converges quadratically in
// 3 to 5; more than this means the step left the basin, and it is halved.
inline constexpr int kKeyTimeNewtonSteps = 12;
// And it is abandoned as soon as max |F| rises above this many times the least it has reached
// in that solve, while above kKeyTimeNewtonStallFloor of the poses' relative motions. In 1800
// key-time solves (true UAMs, D = 2 and 3, tau = 0.1, 0.3, 0.9), 265 Newton solves converged
// after max |F| had risen at all, every one in 5 or more steps; 176 had risen 2x or more (114
// of them 4x to 2e5x: an iteration thrown far off that lands on whatever root is near). Cutting
// those at 2x halves the step instead: the path's own root was recovered more often (the
// generating K 1772 -> 1782 times of 1800) and a failed solve costs 2-4 steps, not 12 (most of
// a fold's cost). Below the floor, max |F| may stall at the rounding of a large K's
// evaluation, which the update test above ends.
inline constexpr double kKeyTimeNewtonGrowth = 2.0;
inline constexpr double kKeyTimeNewtonStallFloor = 1e-6;
// A continuation's step (in its path parameter, 0 to 1) grows by this factor after a success;
// below kKeyTimeMinStep the branch is taken to end (a fold, where dF/dK is singular). Of the
// 1759 paths that reached their end in 1800 key-time solves (true UAMs, D = 2 and 3, tau =
// 0.1, 0.3, 0.9), none took a step below 1e-3 and all but one none below 1e-2; the 145 that
// ended at folds took 32-37 steps each with 1e-6 here and 21-24 with 1e-4, every answer the same.
// With 1e-3 a fold costs ~3 halvings (6 Newton solves) fewer again: the same K bit for bit on
// 2056 solves (those and the benchmark's 256), 3D tau = 0.9 295 -> 218 us a solve; of the paths
// that reached their end in 3556 solves (with 1500 of seed 778: 2D and 3D at tau 0.05 and 0.95,
// 3D at 0.7), the smallest step was 3.6e-3, the next 4.8e-3.
inline constexpr double kKeyTimeStepGrowth = 1.5;
inline constexpr double kKeyTimeMinStep = 1e-3;
// And a path that needs more steps than this is abandoned as well (at most 129, failed ones
// included, on 8000 configurations sampled from true UAMs): it bounds the time one line of
// `uam eval` may take.
inline constexpr int kKeyTimeMaxSteps = 400;
// Two key-time solutions are the same motion when their K agree within this fraction of
// 1 + |K|: Newton stops at kKeyTimeNewtonTolerance eps of F, which leaves K within
// cond(dF/dK) times that (up to ~1e-9 near a fold); distinct real solutions lie O(1) apart.
inline constexpr double kBranchSameK = 1e-6;
// Key-time searches that list every branch (or find none on the principal one) also start from
// this many pseudo-random K through the ends (key_times.cpp), from a fixed seed so that every
// run lists the same motions. Each costs one continuation (~1 ms in 2D, ~3 ms in 3D).
inline constexpr int kKeyTimeRandomSeeds = 12;
inline constexpr unsigned kKeyTimeSeedOfSeeds = 20261221;

// Key times by their spectrum (key_time_spectrum.hpp; docs/math.md, "Key times: the
// spectrum"). sigma_t(lambda) by its series where |t^2 lambda| <= 1: 18 terms leave below
// 1 / 37! ~ 7e-44 of it. Newton's method on det T starts from a grid in mu = sqrt(lambda) of
// this spacing (det T is a sum of products of D sinh's of frequency at most 1, so its roots
// along a line are ~pi / D apart where they do not cluster; a coarser start that misses one is
// caught by the count below: at 0.8 the generating eigenvalues of 1600 of 1600 sampled
// configurations were found, and 0.4 took about four times as long), each step moving at most
// kSpectrumMaxMove in mu, for at most
// kSpectrumNewtonSteps steps; it has converged when a step is within kSpectrumRootTolerance eps
// of 1 + |lambda| (quadratic convergence reaches the rounding of det T in a step or two).
inline constexpr int kSpectrumSeriesTerms = 18;
inline constexpr double kSpectrumGrid = 0.8;
inline constexpr double kSpectrumMaxMove = 0.5;
inline constexpr int kSpectrumNewtonSteps = 40;
inline constexpr double kSpectrumRootTolerance = 16.0;
// Or when a step below kSpectrumStagnation of 1 + |lambda| no longer halves the one before (the
// rounding of det T relative to its slope: where T's terms cancel, at tau near 0 or 1, det T is
// far below their size and a root is found only to ~1e-13). Either way the root must leave T
// singular relative to itself, |det T| <= kSpectrumSingular |T|_F^D (~ sigma_min / sigma_max).
inline constexpr double kSpectrumSingular = 1e-8;
inline constexpr double kSpectrumStagnation = 1e-9;
// Two roots are one when within this fraction of 1 + |lambda| (a simple root is found to
// ~1e-14 of it, a double root to ~1e-8: its roundings split it by sqrt(eps)); a root whose
// imaginary part is within kSpectrumRealRoot of it is real (det T is real on the real axis).
inline constexpr double kSpectrumSameRoot = 1e-7;
inline constexpr double kSpectrumRealRoot = 1e-9;
// A start on the first level of the grid (key_time_spectrum, no deflation there) is given up
// once its iterate comes within kSpectrumKnownBasin of 1 + |r| of a root r already found:
// Newton's method converges quadratically from there, so it would only find r again (~60% of
// the starts did, at 10-40 evaluations of T each). A new root that close to a known one is left
// to the deflated starts of the next level, which this does not stop. At 1e-3 the same K bit
// for bit on 1800 solves and a third fewer evaluations of T in 3D; at 1e-2 the first level
// missed such roots often enough to cost more than it saved (docs/performance.md).
inline constexpr double kSpectrumKnownBasin = 1e-3;
// The stretch searched (Re mu) never exceeds this, whatever the bound from M1 and M2 says:
// sinh(60) ~ 6e25, the stretch of a pose 1e26 times its size.
inline constexpr double kSpectrumMaxStretch = 60.0;
// Key-time K built on D roots are listed where their eigenbasis (unit columns) has condition
// |P|_F |P^-1|_F at most this, each held to its poses within kConditionedResidual eps kappa^2
// (branches.hpp). On the 24,844 motions listed for 8 3D configurations per tau and kind
// (Branches.*KeyTimes*), the pose misses were at most 1.8e-10 for kappa < 10, 1.4e-9 below 30
// and 1.7e-8 below 100 (the solution itself is that poorly conditioned: Newton's method no
// longer lowers it); beyond 100 they reach 1e-5 and more. Below 100 the generating UAM of every
// one of 800 sampled configurations is listed; below 30 only 392 of 400 in 3D.
inline constexpr double kKeyTimeMaxBasisCondition = 100.0;
// The lower bound on a spectrum motion's measure (key_times.cpp, linear_energy) is taken as
// this fraction less: the polish moves K's linear block, a root already, only at its rounding
// (~1e-14 relative at condition 100), and both energies round alike; 1e-6 covers both many
// times over, so a block is skipped only where its measure is surely above the least.
inline constexpr double kKeyTimeEnergyBoundMargin = 1e-6;
// The first of those bounds sums every 6th of the kMeasureNodes quadrature nodes (4 of 24): a
// quarter of the evaluations, enough to set most blocks of a listing aside (their measures are
// orders of magnitude above the least).
inline constexpr int kKeyTimeCoarseEnergyStride = 6;
// The column and row of starts just off the axes (in mu): a nearly real pair (a nearly double
// real root split by the poses) is reached from there, not from the axes.
inline constexpr double kSpectrumNearAxis = 1e-2;
// The grid is refined (its spacing halved) at most this many times while fewer roots are found
// than the argument principle counts (down to a spacing of 0.2, 16 times the starts, each on
// det T deflated by the roots found: a double root, which no refinement separates, costs no
// more than that).
inline constexpr int kSpectrumRefinements = 2;
// The region's turn reaches this far past the bound asked (the first that puts no root on the
// path). At mu = i pi k, T vanishes where |sin(pi k tau)| is within kSpectrumNullRank (a tau
// given to ~1e-8 of p / q), and M2 - (-1)^k I is taken as singular within it (relative rank).
inline constexpr std::array<double, 3> kSpectrumPastBound = {0.2, 0.31, 0.43};
inline constexpr double kSpectrumNullRank = 1e-8;
// The winding number's path steps turn the argument of det T by at most this (a quarter turn
// is far from the half turn at which the count would be ambiguous), halving down to
// kSpectrumMinPathStep in mu: a root on the path, which no count can place.
inline constexpr double kSpectrumArgumentStep = 0.785;
inline constexpr double kSpectrumMinPathStep = 1e-9;

// uam-spline (uam_spline.hpp). Its SQP with the joins' curvature converges quadratically near a
// minimiser: 2 to 10 steps on poses of one UAM and on generic ones; more than kSplineIterations
// from a start, or kSplineHomotopyIterations within a homotopy step, means no convergence, and
// the homotopy gives up after kSplineHomotopySteps steps (they bound one line's time in
// `uam eval` on poses with no spline). It has converged when a step moves no K entry by more than
// kSplineUpdateTolerance eps of the largest (the rounding of the KKT solve) and the joins' local
// velocities agree within kSplineJoinTolerance eps of the largest velocity (C and S are
// evaluated to tens of eps, and the velocities divide by S(1)).
inline constexpr int kSplineIterations = 30;
inline constexpr int kSplineHomotopyIterations = 12;
inline constexpr int kSplineHomotopySteps = 100;
// A homotopy step below this is taken as a fold of the path in p, which the natural-parameter
// continuation cannot pass. On 8 x 300 generic configurations (UamSpline.MeetsGenericPoses*) no
// homotopy that reached p = 1 needed a step below 0.023, while those that failed went on halving
// it to 1e-6; of 160 random lines of `uam eval`, one homotopy needed 1.2e-3 and reached p = 1.
inline constexpr double kSplineHomotopyMinStep = 1.0 / 1024.0;
inline constexpr double kSplineUpdateTolerance = 1024.0;
inline constexpr double kSplineJoinTolerance = 4096.0;
// Where the KKT system is poorly conditioned its solve rounds at cond(KKT) eps, above the
// tolerance above (up to 1.5e-11 of K seen on poses sampled from one UAM): a step below this
// fraction of K that no longer halves the previous one is taken as that rounding. The K found is
// then within about this of the minimiser; the joins and the poses are held to their own bars.
inline constexpr double kSplineStagnation = 1e-10;
// The forward-difference step of the joins' curvature (uam_spline.cpp), relative to 1 + |K|:
// about sqrt(eps), which balances truncation (step) against rounding (eps / step).
inline constexpr double kSplineCurvatureStep = 1.5e-8;
// Two converged starts found the same minimiser when their K_i agree within this fraction of
// 1 + |K|: far above where one minimiser's convergence leaves them, far below the distance
// between two. On 2400 2D and 800 3D configurations at N = 3, 4, 6, 8 (half of them poses of one
// UAM, half moved by 2%), starts on one minimiser agreed within 2.8e-12 and distinct minimisers
// were more than 0.6 apart.
inline constexpr double kSplineSameMinimiser = 1e-8;
// uam-spline tries the first triple's UAM at key times in every piece before any other start
// when the joins' velocity gaps it leaves are within this of the largest velocity: poses of one
// UAM leave the key-time solve's error there (rounding), poses moved by 2% gaps of ~1e-2. Past
// it the search runs as without it; below it, a start that does not end at zero jumps costs
// one SQP run more.
inline constexpr double kSplineOneUamGap = 1e-6;

// --- Every real UAM through the poses (branches.hpp; docs/math.md, "Every real UAM") ---
// The branches listed by default: arccosh values theta (cosh theta = lambda at each eigenvalue
// of G1 or c) with |Im theta| up to this beyond the principal strip |Im theta| <= pi, i.e. local
// frames that turn up to two more whole turns (uam-rest: sqrt K = theta; uam-mid: sqrt K =
// 2 theta). Each eigenvalue then has at most five choices (a 2D configuration at most 25
// branches, a 3D one 125): enough to show that the principal motion is not the only one, cheap
// to list.
inline constexpr double kBranchBound = 4.0 * 3.14159265358979323846;
// The largest bound a caller may ask for: 16 pi beyond the principal strip, at most 17 choices
// an eigenvalue (4913 branches in 3D, about 0.15 s to list at ~30 us each), whose frames still
// turn slowly enough for double precision (|sqrt K| <= 34 pi: cosh and sinh at ~110 rad lose
// about two digits).
inline constexpr double kMaxBranchBound = 16.0 * 3.14159265358979323846;
// The linear block M of G1 or c is taken as derogatory (an eigenvalue lambda whose eigenspace
// has dimension m >= 2, so that non-primary real K form continuous families) when M - lambda I
// has rank D - m within this fraction of max |M|: M carries the rounding of the frames (a few
// eps times their condition, as for kCutRounding), which a uniform scale 2 I given in any frame
// reaches and a distinct pair d apart (|M - lambda I| ~ d) does not.
inline constexpr double kDerogatoryRounding = 1e3 * kEps;
// Branches off the principal one are built on the eigenbasis of X's linear block, also where
// its condition kappa(Q) exceeds kMaxBasisCondition (the principal motion then takes the divided
// differences; a non-principal K with different branches on two nearly equal eigenvalues is
// itself that ill-conditioned), up to this: such a motion rounds like eps kappa(Q)^2 (as
// above), so each is checked against its poses within kConditionedResidual eps kappa(Q)^2 or
// the bound of solve_closed_form, whichever is larger, and never beyond kMaxPoseResidual. At
// kappa(Q) = 1e5 the rounding itself, eps kappa^2 = 2e-6, reaches that cap: beyond it no such
// motion could be verified.
inline constexpr double kMaxBranchBasisCondition = 1e5;
// A uam-mid branch is built only where |S(K / 4)| = |sinh(theta) / theta| >= this at every
// arccosh value theta (theta = i pi n, n != 0, an eigenvalue +-1 of c off the principal branch,
// makes it singular: V is then not determined by the poses; theta = 0, the principal value at 1,
// does not). Its midpoint forms divide by sinh theta and meet the poses exactly whatever they do
// between them, so the pose check cannot see the loss; at 1e-6 V carries at most 1e6 times the
// rounding of Gm - c, 2e-10 of it.
inline constexpr double kBranchMinSinh = 1e-6;
// The integral of |A''(t)|_F^2 over [0, 1] that orders the motions (the measure) is a
// Gauss-Legendre rule of this many nodes: exact for polynomials of degree 2n - 1 = 47, and for
// |A''|^2 ~ cos^2(w t) with |w| <= 10 pi (the default bound's fastest uam-mid turn) within
// ~1e-12 relative (the rule's error falls like (w / 2)^(2n) / (2n)!).
inline constexpr int kMeasureNodes = 24;

}  // namespace uam::thresholds
