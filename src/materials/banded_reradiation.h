#pragma once
// A reradiation matrix on a representation's channels, stored by its non-zero band: light
// only moves to longer wavelengths (Stokes), so row o (emission) holds columns up to o, and
// a measured matrix is zero far below the diagonal too. The light leaving a fluorescent
// vertex is M times the light arriving there (Wilkie et al. 2006, diffuse fluorescent
// surfaces); importance carried from the camera goes the other way, through M^T.
#include <vector>

#include "spectral/representation.h"

namespace prisme {

template <int N>
class BandedReradiation {
 public:
  explicit BandedReradiation(const ChannelMatrix<N>& m) {
    for (int o = 0; o < N; ++o) {
      int lo = N, hi = -1;
      for (int i = 0; i < N; ++i)
        if (m.rows[o][i] != 0.0f) {
          lo = std::min(lo, i);
          hi = i;
        }
      first_[o] = static_cast<int>(values_.size());
      begin_[o] = lo;
      end_[o] = hi + 1;
      for (int i = lo; i <= hi; ++i) values_.push_back(m.rows[o][i]);
      diagonal_[o] = m.rows[o][o];
    }
    for (int i = 0; i < N; ++i) {
      float s = 0.0f;
      for (int o = 0; o < N; ++o) s += m.rows[o][i];
      maxColumnSum_ = std::max(maxColumnSum_, s);
    }
  }

  // Emitted = M · incident: out[o] = sum over i of M[o][i] in[i].
  SampledSpectrum<N> apply(const SampledSpectrum<N>& in) const {
    SampledSpectrum<N> out(0.0f);
    for (int o = 0; o < N; ++o)
      out[o] = dot(values_.data() + first_[o], in.c.data() + begin_[o], end_[o] - begin_[o]);
    return out;
  }

  // The diagonal alone (light that keeps its wavelength): out[o] = M[o][o] in[o].
  SampledSpectrum<N> applyDiagonal(const SampledSpectrum<N>& in) const {
    SampledSpectrum<N> out(0.0f);
    for (int o = 0; o < N; ++o) out[o] = diagonal_[o] * in[o];
    return out;
  }

  // The adjoint, for importance carried from the camera: out[i] = sum over o of M[o][i] in[o].
  SampledSpectrum<N> applyTransposed(const SampledSpectrum<N>& in) const {
    SampledSpectrum<N> out(0.0f);
    for (int o = 0; o < N; ++o) {
      if (in[o] == 0.0f) continue;
      const float* row = values_.data() + first_[o];
      for (int i = begin_[o]; i < end_[o]; ++i) out[i] += row[i - begin_[o]] * in[o];
    }
    return out;
  }

  // Largest column sum: the most energy one excitation channel can send out.
  float maxColumnSum() const { return maxColumnSum_; }

  // Stored entries: the memory the band takes, in floats.
  size_t storedEntries() const { return values_.size(); }

 private:
  // sum of a[i] b[i] over n entries, in kLanes running sums: one sum in a row is a chain of
  // dependent additions the compiler may not reorder, so it runs one product at a time;
  // independent sums run as vector operations. full:1 rows hold hundreds of entries.
  static float dot(const float* a, const float* b, int n) {
    constexpr int kLanes = 8;
    float sums[kLanes] = {};
    int i = 0;
    if constexpr (N >= kLanes)  // (a row is never longer than N)
      for (; i + kLanes <= n; i += kLanes)
        for (int k = 0; k < kLanes; ++k) sums[k] += a[i + k] * b[i + k];
    float s =
        ((sums[0] + sums[4]) + (sums[1] + sums[5])) + ((sums[2] + sums[6]) + (sums[3] + sums[7]));
    for (; i < n; ++i) s += a[i] * b[i];
    return s;
  }

  std::vector<float> values_;
  std::array<int, N> first_{}, begin_{}, end_{};
  std::array<float, N> diagonal_{};
  float maxColumnSum_ = 0.0f;
};

}  // namespace prisme
