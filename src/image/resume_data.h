#pragma once
// What an interrupted or checkpointed EXR carries so that `prisme render --resume` can
// continue it bit-identically: the per-pixel double sums split into two UINT channels
// each (hi and lo 32 bits, stored losslessly), the kept-sample counts, and header
// attributes naming what must match (representation, seed, resolution, the scene file's
// digest, spectral channels). Finished renders carry none of it.
#include <string>

#include "image/exr_io.h"
#include "image/film_sums.h"

namespace prisme {

struct ResumeHeader {
  std::string representation;
  std::string seed;
  std::string sampler;  // empty in files of earlier versions
  std::string integrator;
  bool reradiated = false;  // the sums of the reradiated layer are stored too
  std::string sceneDigest;
  int sppDone = 0;
  int sppTarget = 0;
};

// Adds the channels and attributes (prisme:resumable, prisme:sppTarget,
// prisme:sceneDigest) to an image made by makeExr.
void addResumeData(ExrImage& image, const FilmSums& sums, int sppTarget,
                   const std::string& sceneDigest);

// Reads them back. Throws prisme::Error naming path when the file is not resumable.
FilmSums readResumeData(const ExrImage& image, const std::string& path, ResumeHeader& header);

// FNV-1a (64 bit) of a file's bytes, as 16 hex digits; throws prisme::Error if unreadable.
std::string fileDigest(const std::string& path);

}  // namespace prisme
