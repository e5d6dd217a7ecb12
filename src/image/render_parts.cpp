#include "image/render_parts.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/error.h"
#include "core/parse_number.h"

namespace prisme {
namespace {

std::string quoted(const std::string& path) {
  return "'" + path + "'";
}

std::string attribute(const ExrImage& image, const std::string& name) {
  auto it = image.stringAttributes.find(name);
  return it == image.stringAttributes.end() ? std::string() : it->second;
}

int intAttribute(const ExrImage& image, const std::string& name, const std::string& path) {
  if (std::optional<int> v = parseWhole<int>(attribute(image, name))) return *v;
  throw Error("prisme: error: " + quoted(path) + ": the part attribute " + name +
              " is missing or not a number");
}

std::string range(int first, int end) {
  return std::to_string(first) + "-" + std::to_string(end);
}

std::string describe(const RenderPart& p) {
  return p.shard.kind == ShardKind::Tiles
             ? "tile shard " + std::to_string(p.shard.index) + "/" + std::to_string(p.shard.count)
             : "samples " + range(p.sppFirst, p.sppEnd);
}

// The settings two parts of one render share, with the words that name them.
struct Setting {
  const char* attribute;
  const char* what;
};
constexpr Setting kSettings[] = {
    {"prisme:sceneDigest", "digest of the scene and the files it reads"},
    {"prisme:version", "prisme version"},
    {"prisme:representation", "representation"},
    {"prisme:integrator", "integrator"},
    {"prisme:plan", "render plan"},
    {"prisme:seed", "seed"},
    {"prisme:sampler", "sampler"},
    {"prisme:workingSpace", "working space"},
    {"prisme:resumeSpectralChannels", "spectral channel count"},
    {"prisme:part", "way of sharding"},
};

std::string channelList(const ExrImage& image) {
  std::vector<std::string> names = image.channelNames;
  std::sort(names.begin(), names.end());
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : " ") + n;
  return s;
}

}  // namespace

namespace {

// The packed strip's pixel (px, py) of tile `k` of the shard's own tiles: the whole image's
// pixel, or -1 if it lies beyond the image's edge.
struct TileWalk {
  std::vector<int> tiles;  // the shard's tiles, in order
  int across = 1;
  TileWalk(const RenderShard& shard, int width, int height) {
    across = RenderShard::tilesAcross(width);
    for (int t = 0; t < RenderShard::tileCount(width, height); ++t)
      if (shard.ownsTile(t)) tiles.push_back(t);
  }
  int packedWidth() const { return kRenderTile * std::max<int>(1, static_cast<int>(tiles.size())); }
  template <class F>
  void forEachPixel(int width, int height, F&& f) const {
    for (size_t k = 0; k < tiles.size(); ++k) {
      const int x0 = (tiles[k] % across) * kRenderTile, y0 = (tiles[k] / across) * kRenderTile;
      for (int dy = 0; dy < kRenderTile && y0 + dy < height; ++dy)
        for (int dx = 0; dx < kRenderTile && x0 + dx < width; ++dx)
          f(static_cast<size_t>(y0 + dy) * width + x0 + dx,
            static_cast<size_t>(dy) * packedWidth() + k * kRenderTile + dx);
    }
  }
};

void copyPixel(const FilmSums& from, size_t i, FilmSums& to, size_t j) {
  to.xyz[j] = from.xyz[i];
  to.kept[j] = from.kept[i];
  for (int c = 0; c < from.spectralChannels; ++c)
    to.spectral[j * from.spectralChannels + c] = from.spectral[i * from.spectralChannels + c];
}

}  // namespace

FilmSums packTileShard(const FilmSums& full, const RenderShard& shard) {
  const TileWalk walk(shard, full.width, full.height);
  FilmSums packed(walk.packedWidth(), kRenderTile, full.spectralChannels);
  packed.sppFirst = full.sppFirst;
  packed.sppDone = full.sppDone;
  packed.nonFiniteSamples = full.nonFiniteSamples;
  walk.forEachPixel(full.width, full.height,
                    [&](size_t image, size_t strip) { copyPixel(full, image, packed, strip); });
  return packed;
}

void unpackTileShard(const FilmSums& packed, const RenderShard& shard, FilmSums& image) {
  const TileWalk walk(shard, image.width, image.height);
  walk.forEachPixel(image.width, image.height,
                    [&](size_t full, size_t strip) { copyPixel(packed, strip, image, full); });
}

void addPartAttributes(ExrImage& image, const RenderShard& shard, int sppFirst, int sppEnd,
                       int width, int height) {
  auto& a = image.stringAttributes;
  a["prisme:partImageSize"] = std::to_string(width) + "x" + std::to_string(height);
  if (shard.kind == ShardKind::Tiles)
    a["prisme:partLayout"] = "its tiles side by side in tile order, 16 pixels high";
  a["prisme:part"] = std::string(shardKindName(shard.kind));
  a["prisme:partIndex"] = std::to_string(shard.index);
  a["prisme:partCount"] = std::to_string(shard.count);
  a["prisme:partSamples"] = range(sppFirst, sppEnd);
  a["prisme:partTileSize"] = std::to_string(kRenderTile);
}

RenderPart readRenderPart(const std::string& path) {
  RenderPart p;
  p.path = path;
  try {
    p.image = readExr(path, ExrContent::HeaderOnly);
  } catch (const Error& e) {
    throw Error(std::string("prisme: error: ") + e.what());
  }
  const std::string where = "prisme: error: " + quoted(path) + ": ";
  const std::string kind = attribute(p.image, "prisme:part");
  if (kind.empty())
    throw Error(where + "not a part of a sharded render (render parts with --shard I/N)");
  if (kind != "tiles" && kind != "samples")
    throw Error(where + "unknown kind of part '" + kind + "' (expected tiles or samples)");
  p.shard.kind = kind == "tiles" ? ShardKind::Tiles : ShardKind::Samples;
  p.shard.index = intAttribute(p.image, "prisme:partIndex", path);
  p.shard.count = intAttribute(p.image, "prisme:partCount", path);
  if (p.shard.count < 1 || p.shard.index < 0 || p.shard.index >= p.shard.count)
    throw Error(where + "its shard number " + std::to_string(p.shard.index) + "/" +
                std::to_string(p.shard.count) + " is not a shard of a render");
  if (intAttribute(p.image, "prisme:partTileSize", path) != kRenderTile)
    throw Error(where + "it was cut into tiles of another size than this prisme's (" +
                std::to_string(kRenderTile) + " pixels)");
  const std::string size = attribute(p.image, "prisme:partImageSize");
  char x = 0;
  std::istringstream sizeText(size);
  if (!(sizeText >> p.width >> x >> p.height) || x != 'x' || p.width < 1 || p.height < 1)
    throw Error(where + "the part attribute prisme:partImageSize is missing or not WxH");
  const int stripWidth = p.shard.kind == ShardKind::Tiles
                             ? TileWalk(p.shard, p.width, p.height).packedWidth()
                             : p.width;
  const int stripHeight = p.shard.kind == ShardKind::Tiles ? kRenderTile : p.height;
  if (p.image.width != stripWidth || p.image.height != stripHeight)
    throw Error(where + "corrupt: it is " + std::to_string(p.image.width) + "x" +
                std::to_string(p.image.height) + ", " + describe(p) + " of a " + size +
                " image is " + std::to_string(stripWidth) + "x" + std::to_string(stripHeight));
  if (attribute(p.image, "prisme:resumable") != "yes")
    throw Error(where + "it holds no per-pixel sums to merge");
  p.header.representation = attribute(p.image, "prisme:representation");
  p.header.seed = attribute(p.image, "prisme:seed");
  if (!parseWhole<uint64_t>(p.header.seed))
    throw Error(where + "the part attribute prisme:seed is missing or not a number");
  p.header.sampler = attribute(p.image, "prisme:sampler");
  p.header.sceneDigest = attribute(p.image, "prisme:sceneDigest");
  p.header.sppDone = intAttribute(p.image, "prisme:spp", path);
  p.header.sppTarget = intAttribute(p.image, "prisme:sppTarget", path);
  p.sppFirst = attribute(p.image, "prisme:sppFirst").empty()
                   ? 0
                   : intAttribute(p.image, "prisme:sppFirst", path);
  p.sppEnd = p.header.sppDone;
  const auto expected = p.shard.sampleRange(p.header.sppTarget);
  if (p.shard.kind == ShardKind::Tiles && (p.sppFirst != 0 || p.sppEnd != p.header.sppTarget))
    throw Error(where + "an unfinished part: " + std::to_string(p.sppEnd) + " of " +
                std::to_string(p.header.sppTarget) + " samples per pixel (render it again)");
  if (p.shard.kind == ShardKind::Samples &&
      (p.sppFirst != expected.first || p.sppEnd != expected.second))
    throw Error(where + "an unfinished or inconsistent part: it holds samples " +
                range(p.sppFirst, p.sppEnd) + ", sample shard " + std::to_string(p.shard.index) +
                "/" + std::to_string(p.shard.count) + " of " + std::to_string(p.header.sppTarget) +
                " spp is " + range(expected.first, expected.second) + " (render it again)");
  return p;
}

FilmSums readRenderPartSums(const RenderPart& part) {
  const std::string where = "prisme: error: " + quoted(part.path) + ": ";
  ExrImage image;
  FilmSums sums;
  try {
    image = readExr(part.path);
    ResumeHeader header;
    sums = readResumeData(image, part.path, header);
  } catch (const Error& e) {
    throw Error(where + "its sums cannot be read: " + e.what());
  }
  if (image.stringAttributes != part.image.stringAttributes)
    throw Error(where + "it changed while the parts were merged (merge again)");
  // A damaged or edited file must not slip into the merge as light.
  const int channels = sums.spectralChannels;
  const uint32_t maxKept = static_cast<uint32_t>(part.sppEnd - part.sppFirst);
  std::vector<bool> inImage(sums.kept.size(), part.shard.kind == ShardKind::Samples);
  if (part.shard.kind == ShardKind::Tiles)
    TileWalk(part.shard, part.width, part.height)
        .forEachPixel(part.width, part.height,
                      [&](size_t, size_t strip) { inImage[strip] = true; });
  for (size_t i = 0; i < sums.kept.size(); ++i) {
    const Vec3d& v = sums.xyz[i];
    bool finite = std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    for (int c = 0; c < channels; ++c)
      finite = finite && std::isfinite(sums.spectral[i * channels + c]);
    const std::string pixel = "pixel (" + std::to_string(i % sums.width) + ", " +
                              std::to_string(i / sums.width) + ") of the part";
    if (!finite || sums.kept[i] > maxKept) throw Error(where + "corrupt sums at " + pixel);
    if (!inImage[i] && (sums.kept[i] != 0 || v != Vec3d(0.0)))
      throw Error(where + "corrupt: " + pixel + " has samples but lies beyond the image");
  }
  return sums;
}

PartCoverage checkRenderParts(const std::vector<RenderPart>& parts) {
  if (parts.empty()) throw Error("prisme: error: merge: no parts given");
  const RenderPart& first = parts.front();
  for (const RenderPart& p : parts) {
    const auto differ = [&](const std::string& what, const std::string& mine,
                            const std::string& theirs) {
      return Error("prisme: error: " + quoted(p.path) + " and " + quoted(first.path) +
                   " are parts of different renders: " + what + " " + mine + " against " + theirs);
    };
    for (const Setting& s : kSettings) {
      const std::string mine = attribute(p.image, s.attribute),
                        theirs = attribute(first.image, s.attribute);
      if (mine != theirs) throw differ(s.what, "'" + mine + "'", "'" + theirs + "'");
    }
    if (p.width != first.width || p.height != first.height)
      throw differ("resolution", std::to_string(p.width) + "x" + std::to_string(p.height),
                   std::to_string(first.width) + "x" + std::to_string(first.height));
    if (channelList(p.image) != channelList(first.image))
      throw differ("channels", "[" + channelList(p.image) + "]",
                   "[" + channelList(first.image) + "]");
    if (p.shard.kind == ShardKind::Tiles && p.shard.count != first.shard.count)
      throw differ("shard count", std::to_string(p.shard.count), std::to_string(first.shard.count));
    if (p.shard.kind == ShardKind::Tiles && p.header.sppTarget != first.header.sppTarget)
      throw differ("samples per pixel", std::to_string(p.header.sppTarget),
                   std::to_string(first.header.sppTarget));
  }

  PartCoverage cov;
  cov.kind = first.shard.kind;
  std::vector<size_t> order(parts.size());
  std::iota(order.begin(), order.end(), size_t{0});
  const auto overlap = [&](const RenderPart& a, const RenderPart& b) {
    return Error("prisme: error: " + quoted(a.path) + " (" + describe(a) + ") and " +
                 quoted(b.path) + " (" + describe(b) + ") overlap: merge each part once");
  };
  if (cov.kind == ShardKind::Tiles) {
    cov.count = first.shard.count;
    cov.sppTarget = first.header.sppTarget;
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return parts[a].shard.index < parts[b].shard.index; });
    for (size_t k = 1; k < order.size(); ++k)
      if (parts[order[k]].shard.index == parts[order[k - 1]].shard.index)
        throw overlap(parts[order[k - 1]], parts[order[k]]);
    std::vector<bool> present(static_cast<size_t>(cov.count), false);
    for (const RenderPart& p : parts) present[static_cast<size_t>(p.shard.index)] = true;
    for (int i = 0; i < cov.count; ++i)
      if (!present[static_cast<size_t>(i)])
        cov.missing.push_back("tile shard " + std::to_string(i) + "/" + std::to_string(cov.count));
    const int w = first.width, h = first.height;
    size_t owned = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int tile = (y / kRenderTile) * RenderShard::tilesAcross(w) + x / kRenderTile;
        owned += present[static_cast<size_t>(tile % cov.count)] ? 1 : 0;
      }
    cov.fractionDone = static_cast<double>(owned) / (static_cast<double>(w) * h);
  } else {
    for (const RenderPart& p : parts) cov.sppTarget = std::max(cov.sppTarget, p.header.sppTarget);
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return parts[a].sppFirst < parts[b].sppFirst; });
    int covered = 0, done = 0;
    for (size_t k = 0; k < order.size(); ++k) {
      const RenderPart& p = parts[order[k]];
      if (k > 0 && p.sppFirst < parts[order[k - 1]].sppEnd) throw overlap(parts[order[k - 1]], p);
      if (p.sppFirst > covered) cov.missing.push_back("samples " + range(covered, p.sppFirst));
      covered = p.sppEnd;
      done += p.sppEnd - p.sppFirst;
    }
    if (covered < cov.sppTarget) cov.missing.push_back("samples " + range(covered, cov.sppTarget));
    cov.fractionDone = cov.sppTarget > 0 ? static_cast<double>(done) / cov.sppTarget : 0.0;
  }
  return cov;
}

FilmSums mergeRenderParts(const std::vector<RenderPart>& parts, const PartCoverage& coverage) {
  const RenderPart& first = parts.front();
  FilmSums out(first.width, first.height,
               intAttribute(first.image, "prisme:resumeSpectralChannels", first.path));
  const int channels = out.spectralChannels;
  std::vector<const RenderPart*> order;
  for (const RenderPart& p : parts) order.push_back(&p);
  // Sample ranges are added in sample order, as close as grouping allows to the order a
  // single render adds them in. One part's sums are in memory at a time.
  std::sort(order.begin(), order.end(),
            [](const RenderPart* a, const RenderPart* b) { return a->sppFirst < b->sppFirst; });
  for (const RenderPart* p : order) {
    const FilmSums sums = readRenderPartSums(*p);
    if (sums.spectralChannels != channels)
      throw Error("prisme: error: " + quoted(p->path) + ": its sums do not match its header");
    out.nonFiniteSamples += sums.nonFiniteSamples;
    if (coverage.kind == ShardKind::Tiles) {
      unpackTileShard(sums, p->shard, out);
      continue;
    }
    for (size_t i = 0; i < out.kept.size(); ++i) {
      out.xyz[i] += sums.xyz[i];
      out.kept[i] += sums.kept[i];
      for (int c = 0; c < channels; ++c)
        out.spectral[i * channels + c] += sums.spectral[i * channels + c];
    }
  }
  if (coverage.kind == ShardKind::Tiles) {
    out.sppDone = coverage.sppTarget;
  } else {
    for (const RenderPart* p : order) out.sppDone += p->sppEnd - p->sppFirst;
  }
  return out;
}

}  // namespace prisme
