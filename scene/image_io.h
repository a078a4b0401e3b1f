// Output files: PNG colour images and PFM float images (depth, triangle ids), written to a
// temporary name and renamed, so a failed run never leaves a partial file behind.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ro {

// rgba: width*height packed RGBA8 (R in the low byte), bottom row first (y up).
std::vector<std::uint8_t> encode_png(int width, int height, const std::vector<std::uint32_t>& rgba);

// PFM ("Pf" one channel, "PF" three), little-endian, rows bottom first as PFM specifies.
std::vector<std::uint8_t> encode_pfm(int width, int height, int channels, const std::vector<float>& values);

struct DecodedImage {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint32_t> rgba;  // PNG: RGBA8, bottom row first
  std::vector<float> values;        // PFM: width*height*channels, bottom row first
};

// Before stb_image decodes a file, which must be a PNG (DESIGN.md: textures are .tex or PNG; and
// stb_image 2.27's other decoders have known memory faults: fuzz_png found its JPEG Huffman
// table overflow). Its chunks must each fit in the file, since stb_image allocates a chunk's
// declared length before reading it (fuzz_png: 2 GiB asked by an 82-byte file). Its header's
// size must be at most `max_pixels`, and at most what a file of its length could hold
// (PNG_MAX_PIXELS_PER_BYTE), so a tiny file cannot make the decoder allocate gigabytes. Throws
// InputError naming the file.
inline constexpr std::int64_t PNG_MAX_PIXELS_PER_BYTE = 8 * 1032;  // deflate's largest ratio, at 1 bit per pixel
void check_png(const std::string& path, std::int64_t max_pixels);

// Reads a PNG as RGBA8 rows bottom first. Throws InputError.
DecodedImage read_png(const std::string& path);
// Reads a PFM ("Pf" or "PF", either byte order). Throws InputError on a bad header or short data.
DecodedImage read_pfm(const std::string& path);

// Writes all files or none: each goes to PATH.tmp first, and all are renamed at the end.
void write_files_atomically(const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& files);

}  // namespace ro
