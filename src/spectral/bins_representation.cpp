#include "spectral/bins_representation.h"

#include <cmath>
#include <sstream>

namespace prisme {

int binCount(double step, double lo, double hi) {
  return static_cast<int>(std::floor((hi - lo) / step + 1e-9)) + 1;
}

}  // namespace prisme
