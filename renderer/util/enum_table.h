#pragma once
// Tables indexed by an enum (kMapSlots, kShadingModels, kLightTypes): lookups
// read row size_t(e), so each table checks at compile time that row i is the
// enumerator i (or carries the value i, as a light type's GPU tag).
#include <cstddef>

namespace vkphong {

template <typename Row, size_t N, typename Key>
constexpr bool rows_in_enum_order(const Row (&rows)[N], Key Row::*key) {
  for (size_t i = 0; i < N; ++i)
    if (size_t(rows[i].*key) != i) return false;
  return true;
}

}  // namespace vkphong
