#pragma once
// PNG files read defensively: every PNG that clogsim reads (frames for
// `movie`, baselines, `compare-image` micrographs) goes through here.
//
// 1. checkPng walks the file's chunk structure itself before any decoder
//    sees it: the signature, every chunk's length (inside the file) and CRC
//    (zlib's crc32), IHDR first with a valid width, height, bit depth and
//    colour type, at least one IDAT, IEND last. The image's size is checked
//    against kMaxPngPixels here, before a pixel buffer is allocated.
// 2. decodePng decodes with libpng's "simplified" API (png_image_*), which
//    catches libpng's errors itself (no setjmp here) and hands back its
//    message instead of printing anything; a short or damaged zlib stream
//    in the IDAT chunks is reported this way.
// Every refusal is an IoError "'<file>' is not a readable PNG: <why>".
//
// Values are not converted: 8-bit files give their bytes, 16-bit files
// their 16-bit values (libpng's linear path; a 16-bit image with alpha
// comes back with the colour multiplied by alpha).
#include <cstdint>
#include <string>
#include <vector>

namespace clogsim::render {

/// The largest image read, in pixels (width x height): 100 megapixels,
/// e.g. 10000 x 10000, 300 MB as 8-bit RGB. Larger headers are refused
/// before anything is allocated.
inline constexpr std::uint64_t kMaxPngPixels = 100'000'000;
/// The largest PNG file read at all (it is read into memory whole).
inline constexpr std::uint64_t kMaxPngFileBytes = 1ull << 30;

/// What a PNG's IHDR chunk says.
struct PngHeader {
  int width = 0, height = 0;
  int bitDepth = 0;    ///< 1, 2, 4, 8 or 16
  int colourType = 0;  ///< 0 grey, 2 RGB, 3 palette, 4 grey + alpha, 6 RGBA
};

/// Checks the chunk structure of `bytes`, the content of `path` (see
/// above), and returns its header. Throws IoError naming `path`.
PngHeader checkPng(const std::string& bytes, const std::string& path);

/// Decoded pixels, bottom row first (VTK's order), channels interleaved.
struct PngPixels {
  int width = 0, height = 0;
  int channels = 0;          ///< 1 (grey) or 3 (RGB): alpha is dropped
  bool sixteenBit = false;   ///< values are uint16 (host order) in `data`
  std::vector<unsigned char> data;
};

/// How decodePng gives the pixels back.
enum class PngWanted {
  Rgb8,    ///< always 8-bit RGB; a 16-bit file is refused
  Native,  ///< grey stays grey, 16-bit stays 16-bit (micrographs)
};

/// Reads, checks and decodes the PNG file `path`. Throws IoError naming it.
PngPixels decodePng(const std::string& path, PngWanted wanted);

}  // namespace clogsim::render
