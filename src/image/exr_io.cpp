#include "image/exr_io.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cstddef>
#include <cstring>
#include <exception>
#include <fstream>
#include <optional>
#include <set>

#include "core/error.h"
#include "core/memory_budget.h"
#include "image/atomic_file.h"

namespace prisme {

int ExrImage::findChannel(const std::string& name) const {
  for (std::size_t i = 0; i < channelNames.size(); ++i) {
    if (channelNames[i] == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

// Checked up front because OpenEXR would otherwise read past the end of a short plane
// or silently merge two channels of the same name.
void validate(const std::string& path, const ExrImage& image) {
  const auto fail = [&](const std::string& why) {
    throw Error("cannot write EXR '" + path + "': " + why);
  };
  if (image.width <= 0 || image.height <= 0) {
    fail("invalid size " + std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  if (image.channelNames.empty()) fail("the image has no channels");
  if (image.uintChannelNames.size() != image.uintChannels.size()) fail("unpaired uint channels");
  if (image.channelNames.size() != image.channels.size()) {
    fail(std::to_string(image.channelNames.size()) + " channel names but " +
         std::to_string(image.channels.size()) + " channel planes");
  }
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < image.channels.size(); ++i) {
    const std::string& name = image.channelNames[i];
    if (name.empty()) fail("channel " + std::to_string(i) + " has an empty name");
    if (!seen.insert(name).second) fail("duplicate channel '" + name + "'");
    if (image.channels[i].size() != pixels) {
      fail("channel '" + name + "' has " + std::to_string(image.channels[i].size()) +
           " values, expected " + std::to_string(pixels));
    }
  }
  for (std::size_t i = 0; i < image.uintChannels.size(); ++i) {
    const std::string& name = image.uintChannelNames[i];
    if (name.empty() || !seen.insert(name).second) fail("bad or duplicate channel '" + name + "'");
    if (image.uintChannels[i].size() != pixels) fail("channel '" + name + "' has the wrong size");
  }
}

// OpenEXR's own file stream opens by name; this one writes to the descriptor AtomicOutput
// created with O_EXCL | O_NOFOLLOW (Imf::OStream: write, tellp, seekp; OpenEXR 3.1 ImfIO.h).
class AtomicOStream : public Imf::OStream {
 public:
  explicit AtomicOStream(AtomicOutput& out) : Imf::OStream(out.finalPath().c_str()), out_(out) {}
  void write(const char c[], int n) override { out_.write(c, static_cast<std::size_t>(n)); }
  uint64_t tellp() override { return out_.position(); }
  void seekp(uint64_t pos) override { out_.seek(pos); }

 private:
  AtomicOutput& out_;
};

}  // namespace

void writeExr(AtomicOutput& out, const ExrImage& image) {
  const std::string path = out.finalPath().string();
  validate(path, image);
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const auto& [name, value] : image.stringAttributes) {
      // Header::insert throws on a clash with a predefined attribute of another type
      // (e.g. "compression"); that surfaces below as an error naming the file.
      header.insert(name, Imf::StringAttribute(value));
    }
    Imf::FrameBuffer frameBuffer;
    const std::size_t yStride = sizeof(float) * static_cast<std::size_t>(image.width);
    for (std::size_t i = 0; i < image.channels.size(); ++i) {
      header.channels().insert(image.channelNames[i], Imf::Channel(Imf::FLOAT));
      // Slice wants a mutable pointer for both directions; OutputFile only reads it.
      char* base = reinterpret_cast<char*>(const_cast<float*>(image.channels[i].data()));
      frameBuffer.insert(image.channelNames[i],
                         Imf::Slice(Imf::FLOAT, base, sizeof(float), yStride));
    }
    for (std::size_t i = 0; i < image.uintChannels.size(); ++i) {
      header.channels().insert(image.uintChannelNames[i], Imf::Channel(Imf::UINT));
      char* base = reinterpret_cast<char*>(const_cast<uint32_t*>(image.uintChannels[i].data()));
      frameBuffer.insert(image.uintChannelNames[i],
                         Imf::Slice(Imf::UINT, base, sizeof(uint32_t), yStride));
    }
    AtomicOStream stream(out);
    // The OutputFile writes its offset table in its destructor: close it before the caller
    // finishes the file.
    Imf::OutputFile file(stream, header);
    file.setFrameBuffer(frameBuffer);
    file.writePixels(image.height);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error("cannot write EXR '" + path + "': " + e.what());
  }
}

void writeExr(const std::string& path, const ExrImage& image) {
  validate(path, image);
  AtomicOutput out(path);
  writeExr(out, image);
  out.commit();
}

ExrImage readExr(const std::string& path) {
  return readExr(path, ExrContent::Everything);
}

namespace {

// OpenEXR 3.1 allocates an attribute's value at the size its header declares before reading
// it, so a few bytes declaring a 2 GB string cost 2 GB. The header's layout (OpenEXR file
// layout: magic, version, then name\0 type\0 int32 size, value, ..., a \0 ending each part's
// header) lets every declared size be checked against the bytes the file has first.
void checkAttributeSizes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return;  // OpenEXR reports what cannot be opened
  const std::streamoff fileSize = in.tellg();
  in.seekg(0);
  unsigned char start[8];
  if (!in.read(reinterpret_cast<char*>(start), 8)) return;
  // The magic number 20000630 (little-endian): another kind of file is named as such.
  if (!(start[0] == 0x76 && start[1] == 0x2f && start[2] == 0x31 && start[3] == 0x01)) {
    const bool png = start[0] == 0x89 && start[1] == 'P' && start[2] == 'N' && start[3] == 'G';
    throw Error("cannot read EXR '" + path + "': it is not an OpenEXR file" +
                (png ? std::string(" (it is a PNG)") : std::string()));
  }
  const bool multipart = (start[5] & 0x10) != 0;  // version flag bit 12
  const auto readName = [&](std::string& out) {
    out.clear();
    for (char c; in.get(c);) {
      if (c == '\0') return true;
      if (out.size() >= 255) return false;
      out += c;
    }
    return false;
  };
  const auto corrupt = [&](const std::string& attribute) {
    return Error("cannot read EXR '" + path + "': its header is corrupt: the attribute '" +
                 attribute + "' is malformed");
  };
  for (int part = 0;; ++part) {
    std::string name, type;
    std::set<std::string> seen;
    bool any = false;
    while (true) {
      if (!readName(name)) return;  // truncated: OpenEXR says so
      if (name.empty()) break;      // end of this header
      any = true;
      if (!readName(type)) return;
      unsigned char b[4];
      if (!in.read(reinterpret_cast<char*>(b), 4)) return;
      const int32_t size = static_cast<int32_t>(static_cast<uint32_t>(b[0]) | uint32_t(b[1]) << 8 |
                                                uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24);
      const std::streamoff left = fileSize - in.tellg();
      if (size < 0 || size > left)
        throw Error("cannot read EXR '" + path + "': its header is corrupt: the attribute '" +
                    name + "' declares " + std::to_string(size) + " bytes, the file has " +
                    std::to_string(left) + " left");
      seen.insert(name);
      if (type == "chlist") {
        // Each channel: name\0, int32 type, uint8 pLinear, 3 reserved, int32 x and y
        // sampling; then \0. A list that overruns its size or samples by < 1 is refused.
        std::string value(static_cast<size_t>(size), '\0');
        if (!in.read(value.data(), size)) return;
        size_t at = 0;
        while (at < value.size() && value[at] != '\0') {
          const size_t end = value.find('\0', at);
          if (end == std::string::npos || end + 17 > value.size()) throw corrupt("channels");
          int32_t field[4];
          std::memcpy(field, value.data() + end + 1, sizeof field);
          if (field[0] < 0 || field[0] > 2 || field[2] < 1 || field[3] < 1)
            throw corrupt("channels");
          at = end + 17;
        }
        if (at + 1 != value.size()) throw corrupt("channels");
        continue;
      }
      in.seekg(size, std::ios::cur);
    }
    if (part == 0 && !multipart)
      for (const char* required :
           {"channels", "compression", "dataWindow", "displayWindow", "lineOrder",
            "pixelAspectRatio", "screenWindowCenter", "screenWindowWidth"})
        if (!seen.count(required))
          throw Error("cannot read EXR '" + path + "': its header lacks the required attribute '" +
                      required + "'");
    if (!multipart || !any || part > 1024) return;
  }
}

}  // namespace

ExrImage readExr(const std::string& path, ExrContent content) {
  const bool pixelsToo = content == ExrContent::Everything;
  try {
    checkAttributeSizes(path);
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i dataWindow = header.dataWindow();
    ExrImage image;
    image.width = dataWindow.max.x - dataWindow.min.x + 1;
    image.height = dataWindow.max.y - dataWindow.min.y + 1;
    const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
    // The header alone can ask for any data window (a few bytes declaring 10^6 x 10^6
    // pixels): refused before the planes are allocated, like an oversized PNG header.
    std::size_t channelCount = 0;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) ++channelCount;
    if (std::optional<std::string> why =
            exceedsMemory(saturatingBytes(saturatingBytes(pixels, channelCount), sizeof(float)),
                          "its data window of " + std::to_string(image.width) + "x" +
                              std::to_string(image.height) + " pixels in " +
                              std::to_string(channelCount) + " channels",
                          "reading")) {
      throw Error("cannot read EXR '" + path + "': " + *why);
    }

    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
      if (it.channel().type == Imf::UINT) {
        image.uintChannelNames.emplace_back(it.name());
        image.uintChannels.emplace_back(pixelsToo ? pixels : 0, 0u);
      } else {
        image.channelNames.emplace_back(it.name());
        image.channels.emplace_back(pixelsToo ? pixels : 0, 0.0f);
      }
    }
    if (pixelsToo) {
      Imf::FrameBuffer frameBuffer;
      for (std::size_t i = 0; i < image.uintChannels.size(); ++i) {
        frameBuffer.insert(image.uintChannelNames[i],
                           Imf::Slice::Make(Imf::UINT, image.uintChannels[i].data(), dataWindow));
      }
      for (std::size_t i = 0; i < image.channels.size(); ++i) {
        // Slice::Make offsets the base pointer for a data window not starting at (0,0)
        // without forming an out-of-range pointer ourselves; FLOAT converts half/uint.
        frameBuffer.insert(image.channelNames[i],
                           Imf::Slice::Make(Imf::FLOAT, image.channels[i].data(), dataWindow));
      }
      file.setFrameBuffer(frameBuffer);
      file.readPixels(dataWindow.min.y, dataWindow.max.y);
    }

    for (auto it = header.begin(); it != header.end(); ++it) {
      if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) {
        image.stringAttributes[it.name()] = s->value();
      }
    }
    return image;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error("cannot read EXR '" + path + "': " + e.what());
  }
}

}  // namespace prisme
