#include "scene/gltf_values.h"

#include <cmath>

#include "util/error.h"

namespace vkphong {

std::vector<double> json_numbers(const tinygltf::Value& v, size_t n, const std::string& where) {
  if (!v.IsArray() || v.ArrayLen() != n)
    fail(ErrorKind::Input, where + ": expected an array of " + std::to_string(n) + " numbers");
  std::vector<double> out(n);
  for (size_t i = 0; i < n; ++i) {
    const tinygltf::Value& e = v.Get(int(i));
    if (!e.IsNumber()) fail(ErrorKind::Input, where + "[" + std::to_string(i) + "]: not a number");
    out[i] = e.GetNumberAsDouble();
    if (!std::isfinite(out[i])) fail(ErrorKind::Input, where + "[" + std::to_string(i) + "]: not finite");
  }
  return out;
}

double json_number(const tinygltf::Value& v, const std::string& where) {
  if (!v.IsNumber()) fail(ErrorKind::Input, where + ": expected a number");
  double d = v.GetNumberAsDouble();
  if (!std::isfinite(d)) fail(ErrorKind::Input, where + ": not finite");
  return d;
}

}  // namespace vkphong
