#include <charconv>
#include <sstream>

#include "spectral/representation_dispatch.h"

namespace prisme {

RepresentationSpec RepresentationSpec::parse(std::string_view text) {
  RepresentationSpec spec;
  std::string_view head = text.substr(0, text.find(':'));
  const bool hasArgument = text.find(':') != text.npos;  // "hero:" is an error, not hero:4
  std::string_view arg =
      text.find(':') == text.npos ? std::string_view() : text.substr(text.find(':') + 1);
  auto number = [&](double lo, double hi, const char* what) {
    double v = 0.0;
    auto [end, ec] = std::from_chars(arg.data(), arg.data() + arg.size(), v);
    if (ec != std::errc() || end != arg.data() + arg.size() || !(v >= lo && v <= hi)) {
      std::ostringstream m;
      m << "representation '" << text << "': " << what << " must be a number in [" << lo << ", "
        << hi << "]";
      throw Error(m.str());
    }
    return v;
  };
  if (head == "rgb" && !hasArgument) {
    spec.kind = Kind::Rgb;
  } else if (head == "meyer" && !hasArgument) {
    spec.kind = Kind::Meyer;
  } else if (head == "hero") {
    spec.kind = Kind::Hero;
    if (hasArgument) {
      double n = number(1, 16, "the wavelength count N of hero:N");
      if (n != std::floor(n))
        throw Error("representation '" + std::string(text) + "': N must be an integer");
      spec.heroCount = static_cast<int>(n);
    }
  } else if (head == "full") {
    spec.kind = Kind::Full;
    if (hasArgument) spec.step = number(1, 100, "the bin width STEP (nm) of full:STEP");
  } else {
    throw Error("unknown representation '" + std::string(text) +
                "'; expected rgb, meyer, hero:N (N = 1..16) or full:STEP (STEP in nm)");
  }
  return spec;
}

std::string RepresentationSpec::name() const {
  std::ostringstream s;
  switch (kind) {
    case Kind::Rgb:
      return "rgb";
    case Kind::Meyer:
      return "meyer";
    case Kind::Hero:
      s << "hero:" << heroCount;
      return s.str();
    case Kind::Full:
      s << "full:" << step;
      return s.str();
  }
  return "?";
}

}  // namespace prisme
