#include "core/output/double_bits.hpp"

#include <cstring>
#include <string>

#include "core/api/error.hpp"

namespace strand {

using json = nlohmann::json;

void put_le(std::vector<std::uint8_t>& out, std::uint64_t value, int bytes) {
  for (int k = 0; k < bytes; ++k) out.push_back(static_cast<std::uint8_t>(value >> (8 * k)));
}

std::uint64_t get_le(const std::uint8_t* in, int bytes) {
  std::uint64_t value = 0;
  for (int k = 0; k < bytes; ++k) value |= static_cast<std::uint64_t>(in[k]) << (8 * k);
  return value;
}

json double_bits(std::span<const double> values) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(8 * values.size());
  for (double x : values) {
    std::uint64_t u = 0;
    std::memcpy(&u, &x, sizeof u);
    put_le(bytes, u, 8);
  }
  return json::binary(std::move(bytes));
}

json double_bits(double value) { return double_bits(std::span<const double>(&value, 1)); }

std::vector<double> doubles_from_bits(const json& j) {
  if (!j.is_binary()) throw Error("expected raw doubles (a byte string), found " + std::string(j.type_name()));
  const auto& bytes = j.get_binary();
  if (bytes.size() % 8 != 0) throw Error("raw doubles of " + std::to_string(bytes.size()) + " bytes, not a multiple of 8");
  std::vector<double> out(bytes.size() / 8);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::uint64_t u = get_le(bytes.data() + 8 * i, 8);
    std::memcpy(&out[i], &u, sizeof u);
  }
  return out;
}

double double_from_bits(const json& j) {
  const std::vector<double> v = doubles_from_bits(j);
  if (v.size() != 1) throw Error("expected one raw double, found " + std::to_string(v.size()));
  return v[0];
}

}  // namespace strand
