// The built-in animations (results/animate/ of `uam experiments`, or `uam animate --builtin`):
// the letter S carried by sam, uam-mid and bisam side by side as one SVG animation, the same
// under uam-mid as a .glb, and a torus carried by a 3D uam-mid as a .glb (docs/animate.md).
#pragma once

#include <iosfwd>
#include <string>

namespace uam {

/// Writes the animations into `out_dir` and lists them on `log`; 0, or 2 when a motion or shape
/// fails (never, for the built-in ones: a test), or 3 when a file cannot be written.
int run_animation_set(const std::string& out_dir, std::ostream& log, std::ostream& err);

}  // namespace uam
