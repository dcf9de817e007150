// The error channel of the renderer: the machine cannot render (no OSMesa,
// GL calls reaching the wrong library, Graphviz failing) or the request is
// beyond its limits. The app prints the message and exits with code 2.
#pragma once

#include <stdexcept>

namespace asmplan::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace asmplan::render
