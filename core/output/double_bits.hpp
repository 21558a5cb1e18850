#pragma once
// Doubles saved bit for bit in JSON (checkpoints, the frame writers' saved state): as raw
// little-endian IEEE-754 bytes in a binary value, never as decimal text.
#include <cstdint>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

namespace strand {

/// Appends the low `bytes` bytes of value, least significant first; and reads them back.
void put_le(std::vector<std::uint8_t>& out, std::uint64_t value, int bytes);
std::uint64_t get_le(const std::uint8_t* in, int bytes);

/// Doubles as raw little-endian IEEE-754 bytes in a JSON binary value, and back (throws
/// strand::Error unless j is binary of a multiple of 8 bytes).
nlohmann::json double_bits(std::span<const double> values);
nlohmann::json double_bits(double value);
std::vector<double> doubles_from_bits(const nlohmann::json& j);
double double_from_bits(const nlohmann::json& j);

}  // namespace strand
