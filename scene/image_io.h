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

// Writes all files or none: each goes to PATH.tmp first, and all are renamed at the end.
void write_files_atomically(const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& files);

}  // namespace ro
