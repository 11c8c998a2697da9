#include "PngFile.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/Errors.h"

namespace clogsim::render {
namespace fs = std::filesystem;
namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw IoError("'" + path + "' is not a readable PNG: " + why);
}

std::uint32_t bigEndian32(const std::string& b, std::size_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(b.data() + at);
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

// The whole file, refusing what is not a regular file of a sane size first.
std::string readWhole(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) refuse(path, "no such file");
  if (fs::is_directory(st)) refuse(path, "it is a folder");
  if (!fs::is_regular_file(st)) refuse(path, "not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) refuse(path, "cannot read it (" + ec.message() + ")");
  if (size == 0) refuse(path, "empty file");
  if (size > kMaxPngFileBytes)
    refuse(path, "the file has " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(kMaxPngFileBytes >> 20) + " MiB read at most");
  std::ifstream in(path, std::ios::binary);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in || !in.read(bytes.data(), static_cast<std::streamsize>(size)))
    refuse(path, std::string("cannot read it (") + std::strerror(errno) + ")");
  return bytes;
}

bool validDepth(int colourType, int depth) {
  switch (colourType) {
    case 0: return depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
    case 3: return depth == 1 || depth == 2 || depth == 4 || depth == 8;
    case 2: case 4: case 6: return depth == 8 || depth == 16;
    default: return false;
  }
}

// The IHDR chunk's 13 bytes at `at`: size, depth and the limits.
PngHeader parseHeader(const std::string& b, std::size_t at, const std::string& path) {
  const std::uint32_t w = bigEndian32(b, at), h = bigEndian32(b, at + 4);
  const std::string size = std::to_string(w) + " x " + std::to_string(h);
  if (w == 0 || h == 0) refuse(path, "the header says " + size + " pixels");
  if (w > 0x7fffffffu || h > 0x7fffffffu) refuse(path, "the header's size " + size + " is invalid");
  if (std::uint64_t{w} * h > kMaxPngPixels)
    refuse(path, "the header says " + size + " pixels, more than the limit of " +
                     std::to_string(kMaxPngPixels / 1'000'000) + " megapixels");
  PngHeader hd;
  hd.width = static_cast<int>(w);
  hd.height = static_cast<int>(h);
  hd.bitDepth = static_cast<unsigned char>(b[at + 8]);
  hd.colourType = static_cast<unsigned char>(b[at + 9]);
  if (!validDepth(hd.colourType, hd.bitDepth))
    refuse(path, "the header's colour type " + std::to_string(hd.colourType) + " with bit depth " +
                     std::to_string(hd.bitDepth) + " is invalid");
  if (b[at + 10] != 0 || b[at + 11] != 0 || (b[at + 12] != 0 && b[at + 12] != 1))
    refuse(path, "the header names an unknown compression, filter or interlace method");
  return hd;
}

}  // namespace

PngHeader checkPng(const std::string& b, const std::string& path) {
  const std::size_t n = b.size();
  if (n == 0) refuse(path, "empty file");
  if (std::memcmp(b.data(), kSignature, std::min<std::size_t>(n, 8)) != 0) refuse(path, "no PNG signature");
  if (n < 8) refuse(path, "truncated in the signature");
  PngHeader header;
  bool idat = false;
  for (std::size_t at = 8, index = 0;; ++index) {
    if (at + 8 > n) refuse(path, "truncated (no IEND chunk; the file ends at byte " + std::to_string(n) + ")");
    const std::uint32_t length = bigEndian32(b, at);
    const std::string type = b.substr(at + 4, 4);
    const std::string where = "the '" + type + "' chunk at byte " + std::to_string(at);
    if (length > 0x7fffffffu) refuse(path, where + " has an invalid length");
    if (at + 12 + length > n) refuse(path, "truncated (" + where + " runs past the end of the file)");
    const auto crc = static_cast<std::uint32_t>(
        ::crc32(0L, reinterpret_cast<const Bytef*>(b.data() + at + 4), static_cast<uInt>(length + 4)));
    if (crc != bigEndian32(b, at + 8 + length)) refuse(path, "bad CRC in " + where);
    if (index == 0) {
      if (type != "IHDR" || length != 13) refuse(path, "the first chunk is not a 13-byte IHDR header");
      header = parseHeader(b, at + 8, path);
    } else if (type == "IHDR") {
      refuse(path, "a second IHDR header at byte " + std::to_string(at));
    }
    idat = idat || type == "IDAT";
    if (type == "IEND") break;
    at += 12 + length;
  }
  if (!idat) refuse(path, "no image data (IDAT chunk)");
  return header;
}

namespace {

// Frees libpng's reading state however decodePng leaves.
struct ImageGuard {
  png_image image{};
  ImageGuard() { image.version = PNG_IMAGE_VERSION; }
  ~ImageGuard() { png_image_free(&image); }
  ImageGuard(const ImageGuard&) = delete;
  ImageGuard& operator=(const ImageGuard&) = delete;
};

// Removes the last of `channels` interleaved samples of `bytesPerSample` each.
void dropAlpha(std::vector<unsigned char>& data, int channels, int bytesPerSample) {
  const std::size_t in = static_cast<std::size_t>(channels) * bytesPerSample, out = in - bytesPerSample;
  const std::size_t pixels = data.size() / in;
  for (std::size_t i = 0; i < pixels; ++i) std::memmove(data.data() + i * out, data.data() + i * in, out);
  data.resize(pixels * out);
}

}  // namespace

PngPixels decodePng(const std::string& path, PngWanted wanted) {
  const std::string bytes = readWhole(path);
  const PngHeader header = checkPng(bytes, path);
  if (wanted == PngWanted::Rgb8 && header.bitDepth == 16)
    refuse(path, "it has 16 bits per channel; only 8-bit images are read here");
  ImageGuard g;
  if (!png_image_begin_read_from_memory(&g.image, bytes.data(), bytes.size()))
    refuse(path, g.image.message);
  const bool alpha = (g.image.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  const bool colour = wanted == PngWanted::Rgb8 || (g.image.format & PNG_FORMAT_FLAG_COLOR) != 0;
  const bool linear = wanted == PngWanted::Native && header.bitDepth == 16;
  g.image.format = (alpha ? PNG_FORMAT_FLAG_ALPHA : 0u) | (colour ? PNG_FORMAT_FLAG_COLOR : 0u) |
                   (linear ? PNG_FORMAT_FLAG_LINEAR : 0u);
  const int channels = (colour ? 3 : 1) + (alpha ? 1 : 0), sampleBytes = linear ? 2 : 1;
  PngPixels px;
  px.width = header.width;
  px.height = header.height;
  px.sixteenBit = linear;
  px.data.resize(static_cast<std::size_t>(px.width) * px.height * channels * sampleBytes);
  // A negative stride: libpng writes the bottom row first, as VTK stores images.
  const auto stride = -static_cast<png_int_32>(px.width * channels);
  if (!png_image_finish_read(&g.image, nullptr, px.data.data(), stride, nullptr)) refuse(path, g.image.message);
  if (alpha) dropAlpha(px.data, channels, sampleBytes);
  px.channels = colour ? 3 : 1;
  return px;
}

}  // namespace clogsim::render
