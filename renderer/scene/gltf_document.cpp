#include "scene/gltf_document.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "scene/data_uri.h"
#include "scene/gltf_file_access.h"
#include "scene/gltf_messages.h"
#include "util/error.h"

namespace vkphong {
namespace {

using json = nlohmann::json;

// JSON nested deeper than this is refused before any parser recurses into it
// (nlohmann and tinygltf both recurse; 100 000 nested '[' would overflow the stack).
constexpr int kMaxJsonDepth = 256;

void check_json_depth(const char* text, size_t size) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < size; ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        fail(ErrorKind::Input, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

json parse_json(const char* text, size_t size) {
  size_t i = 0;
  if (size >= 3 && static_cast<unsigned char>(text[0]) == 0xEF && static_cast<unsigned char>(text[1]) == 0xBB &&
      static_cast<unsigned char>(text[2]) == 0xBF)
    i = 3;  // a UTF-8 byte order mark
  while (i < size && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
  if (i == size) fail(ErrorKind::Input, size ? "not a glTF file: it holds only white space" : "the file is empty");
  if (text[i] != '{') fail(ErrorKind::Input, "not a glTF file (JSON or GLB)");
  check_json_depth(text + i, size - i);
  try {
    return json::parse(text + i, text + size);
  } catch (const json::parse_error& e) {
    // e.what() quotes the offending bytes; say where instead.
    fail(ErrorKind::Input, "not valid JSON (a glTF file): the text breaks at byte " + std::to_string(e.byte + i));
  } catch (const json::out_of_range&) {
    fail(ErrorKind::Input, "not valid glTF JSON: a number is past the range of a double (e.g. 1e309)");
  }
}

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::null: return "null";
    case json::value_t::number_float: return "a fractional number";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "an integer";
    default: return "something else";
  }
}

enum class Kind { Index, Uint, Number, String, Bool, Object, Array, IndexArray, NumberArray, ObjectArray, StringArray };

const char* expected(Kind k) {
  switch (k) {
    case Kind::Index:
    case Kind::Uint: return "a non-negative integer";
    case Kind::Number: return "a number";
    case Kind::String: return "a string";
    case Kind::Bool: return "a boolean";
    case Kind::Object: return "an object";
    case Kind::Array: return "an array";
    case Kind::IndexArray: return "an array of non-negative integers";
    case Kind::NumberArray: return "an array of numbers";
    case Kind::ObjectArray: return "an array of objects";
    case Kind::StringArray: return "an array of strings";
  }
  return "";
}

// An integer written as 4 or 4.0 (valid JSON numbers both), within int32 for
// indices (tinygltf keeps them as int) and within 2^53 for sizes.
bool whole(const json& v, bool index) {
  if (!v.is_number()) return false;
  const double d = v.get<double>();
  if (!(d >= 0.0) || std::floor(d) != d) return false;
  return index ? d <= 2147483647.0 : d <= 9007199254740992.0;
}

bool fits(const json& v, Kind k) {
  auto all = [&](auto pred) {
    if (!v.is_array()) return false;
    for (const auto& e : v)
      if (!pred(e)) return false;
    return true;
  };
  switch (k) {
    case Kind::Index: return whole(v, true);
    case Kind::Uint: return whole(v, false);
    case Kind::Number: return v.is_number();
    case Kind::String: return v.is_string();
    case Kind::Bool: return v.is_boolean();
    case Kind::Object: return v.is_object();
    case Kind::Array: return v.is_array();
    case Kind::IndexArray: return all([](const json& e) { return whole(e, true); });
    case Kind::NumberArray: return all([](const json& e) { return e.is_number(); });
    case Kind::ObjectArray: return all([](const json& e) { return e.is_object(); });
    case Kind::StringArray: return all([](const json& e) { return e.is_string(); });
  }
  return false;
}

struct Member {
  const char* name;
  Kind kind;
  bool required = false;
};

// Members whose type the loader relies on. A wrong type is an error naming the
// member and the type expected; an integer written as 4.0 becomes 4.
void check_members(json& object, const std::string& where, std::initializer_list<Member> members) {
  const std::string prefix = where.empty() ? "" : where + ".";
  for (const Member& m : members) {
    auto it = object.find(m.name);
    if (it == object.end()) {
      if (m.required) fail(ErrorKind::Input, prefix + m.name + ": missing (required, " + expected(m.kind) + ")");
      continue;
    }
    if (!fits(*it, m.kind))
      fail(ErrorKind::Input, prefix + m.name + ": expected " + expected(m.kind) + ", found " + type_name(*it));
    if (m.kind == Kind::Index || m.kind == Kind::Uint) *it = it->get<uint64_t>();
    if (m.kind == Kind::IndexArray)
      for (auto& e : *it) e = e.get<uint64_t>();
  }
  auto ext = object.find("extensions");
  if (ext != object.end() && !ext->is_object())
    fail(ErrorKind::Input, prefix + "extensions: expected an object, found " + type_name(*ext));
  auto name = object.find("name");
  if (name != object.end() && !name->is_string())
    fail(ErrorKind::Input, prefix + "name: expected a string, found " + type_name(*name));
}

// accessors[i], with its sparse storage.
void check_schema_accessor(json& a, const std::string& w) {
  check_members(a, w, {{"bufferView", Kind::Index}, {"byteOffset", Kind::Uint}, {"componentType", Kind::Uint, true},
                       {"normalized", Kind::Bool}, {"count", Kind::Uint, true}, {"type", Kind::String, true},
                       {"min", Kind::NumberArray}, {"max", Kind::NumberArray}, {"sparse", Kind::Object}});
  if (a.contains("sparse")) {
    json& s = a["sparse"];
    check_members(s, w + ".sparse", {{"count", Kind::Uint, true}, {"indices", Kind::Object, true}, {"values", Kind::Object, true}});
    check_members(s["indices"], w + ".sparse.indices",
                  {{"bufferView", Kind::Index, true}, {"byteOffset", Kind::Uint}, {"componentType", Kind::Uint, true}});
    check_members(s["values"], w + ".sparse.values", {{"bufferView", Kind::Index, true}, {"byteOffset", Kind::Uint}});
  }
}

// meshes[i], with its primitives' attribute indices made integers.
void check_schema_mesh(json& m, const std::string& w) {
  check_members(m, w, {{"primitives", Kind::ObjectArray, true}, {"weights", Kind::NumberArray}});
  json& prims = m["primitives"];
  for (size_t p = 0; p < prims.size(); ++p) {
    const std::string pw = w + ".primitives[" + std::to_string(p) + "]";
    check_members(prims[p], pw, {{"attributes", Kind::Object, true}, {"indices", Kind::Index}, {"material", Kind::Index},
                                 {"mode", Kind::Uint}, {"targets", Kind::ObjectArray}});
    for (auto it = prims[p]["attributes"].begin(); it != prims[p]["attributes"].end(); ++it) {
      if (!whole(*it, true))
        fail(ErrorKind::Input, pw + ".attributes." + printable(it.key()) + ": expected an accessor index, found " + type_name(*it));
      *it = it->get<uint64_t>();
    }
  }
}

// The root's arrays whose elements are objects, with their members.
// Over 60 lines on purpose: a table, one row per kind of glTF object.
void check_schema(json& doc) {
  check_members(doc, "", {{"asset", Kind::Object, true}, {"scene", Kind::Index}, {"extensionsUsed", Kind::StringArray},
                                  {"extensionsRequired", Kind::StringArray}});
  const char* lists[] = {"accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials",
                         "meshes", "nodes", "samplers", "scenes", "skins", "textures"};
  for (const char* list : lists) {
    auto it = doc.find(list);
    if (it == doc.end()) continue;
    if (!fits(*it, Kind::ObjectArray))
      fail(ErrorKind::Input, std::string(list) + ": expected an array of objects, found " +
                                 (it->is_array() ? "an array holding something else" : type_name(*it)));
  }
  auto each = [&](const char* list, auto&& check) {
    auto it = doc.find(list);
    if (it == doc.end()) return;
    for (size_t i = 0; i < it->size(); ++i) check((*it)[i], std::string(list) + "[" + std::to_string(i) + "]");
  };
  each("accessors", check_schema_accessor);
  each("buffers", [](json& b, const std::string& w) {
    check_members(b, w, {{"uri", Kind::String}, {"byteLength", Kind::Uint, true}});
    if (b["byteLength"].get<uint64_t>() == 0) fail(ErrorKind::Input, w + ".byteLength: must be at least 1");
  });
  each("bufferViews", [](json& v, const std::string& w) {
    check_members(v, w, {{"buffer", Kind::Index, true}, {"byteOffset", Kind::Uint}, {"byteLength", Kind::Uint, true},
                         {"byteStride", Kind::Uint}, {"target", Kind::Uint}});
    if (v.contains("byteStride")) {
      const uint64_t s = v["byteStride"].get<uint64_t>();
      if (s < 4 || s > 252 || s % 4)
        fail(ErrorKind::Input, w + ".byteStride: " + std::to_string(s) + " is not allowed (glTF: 4 to 252, a multiple of 4)");
    }
  });
  each("cameras", [](json& c, const std::string& w) {
    check_members(c, w, {{"type", Kind::String, true}, {"perspective", Kind::Object}, {"orthographic", Kind::Object}});
  });
  each("images", [](json& i, const std::string& w) {
    check_members(i, w, {{"uri", Kind::String}, {"mimeType", Kind::String}, {"bufferView", Kind::Index}});
  });
  each("materials", [](json& m, const std::string& w) {
    check_members(m, w, {{"pbrMetallicRoughness", Kind::Object}, {"normalTexture", Kind::Object},
                         {"occlusionTexture", Kind::Object}, {"emissiveTexture", Kind::Object},
                         {"emissiveFactor", Kind::NumberArray}, {"alphaMode", Kind::String}, {"alphaCutoff", Kind::Number},
                         {"doubleSided", Kind::Bool}});
  });
  each("meshes", check_schema_mesh);
  each("nodes", [](json& n, const std::string& w) {
    check_members(n, w, {{"camera", Kind::Index}, {"children", Kind::IndexArray}, {"skin", Kind::Index},
                         {"matrix", Kind::NumberArray}, {"mesh", Kind::Index}, {"rotation", Kind::NumberArray},
                         {"scale", Kind::NumberArray}, {"translation", Kind::NumberArray}, {"weights", Kind::NumberArray}});
  });
  each("samplers", [](json& s, const std::string& w) {
    check_members(s, w, {{"magFilter", Kind::Uint}, {"minFilter", Kind::Uint}, {"wrapS", Kind::Uint}, {"wrapT", Kind::Uint}});
  });
  each("scenes", [](json& s, const std::string& w) { check_members(s, w, {{"nodes", Kind::IndexArray}}); });
  each("textures", [](json& t, const std::string& w) { check_members(t, w, {{"sampler", Kind::Index}, {"source", Kind::Index}}); });
  each("skins", [](json& s, const std::string& w) {
    check_members(s, w, {{"inverseBindMatrices", Kind::Index}, {"skeleton", Kind::Index}, {"joints", Kind::IndexArray, true}});
  });
  each("animations", [](json& a, const std::string& w) {
    check_members(a, w, {{"channels", Kind::ObjectArray, true}, {"samplers", Kind::ObjectArray, true}});
  });
}

// glTF 1.0 (and anything not 2.x) is refused before its members are judged
// by the 2.0 schema: 1.0 keeps its objects in dictionaries, not arrays.
void check_version(const json& doc) {
  const std::string convert =
      "vkphong reads glTF 2.0; convert the file first (e.g. gltf-pipeline -i in.gltf -o out.gltf, which upgrades 1.0)";
  auto asset = doc.find("asset");
  if (asset == doc.end() || !asset->is_object()) {
    for (const char* list : {"meshes", "nodes", "accessors", "buffers", "materials"}) {
      auto it = doc.find(list);
      if (it != doc.end() && it->is_object()) fail(ErrorKind::Input, "a glTF 1.0 file (objects keyed by name); " + convert);
    }
    fail(ErrorKind::Input, "asset: missing (required: a glTF 2.0 file has \"asset\": {\"version\": \"2.0\"})");
  }
  auto version = asset->find("version");
  if (version == asset->end() || !version->is_string())
    fail(ErrorKind::Input, "asset.version: missing or not a string (a glTF 2.0 file says \"2.0\")");
  const std::string v = version->get<std::string>();
  if (v.rfind("1.", 0) == 0 || v == "1") fail(ErrorKind::Input, "a glTF " + quoted(v) + " file (asset.version); " + convert);
  if (v.rfind("2.", 0) != 0) fail(ErrorKind::Input, "asset.version " + quoted(v) + ": vkphong reads glTF 2.x");
}

bool valid_accessor_type(const std::string& t) {
  return t == "SCALAR" || t == "VEC2" || t == "VEC3" || t == "VEC4" || t == "MAT2" || t == "MAT3" || t == "MAT4";
}

bool valid_component_type(uint64_t c) { return c >= 5120 && c <= 5126 && c != 5124; }

// nlohmann JSON as a tinygltf::Value (depth already bounded).
tinygltf::Value to_value(const json& j) {
  if (j.is_boolean()) return tinygltf::Value(j.get<bool>());
  if (j.is_number_integer() && j.get<int64_t>() >= INT32_MIN && j.get<int64_t>() <= INT32_MAX)
    return tinygltf::Value(int(j.get<int64_t>()));
  if (j.is_number()) return tinygltf::Value(j.get<double>());
  if (j.is_string()) return tinygltf::Value(j.get<std::string>());
  if (j.is_array()) {
    tinygltf::Value::Array a;
    for (const auto& e : j) a.push_back(to_value(e));
    return tinygltf::Value(std::move(a));
  }
  if (j.is_object()) {
    tinygltf::Value::Object o;
    for (auto it = j.begin(); it != j.end(); ++it) o[it.key()] = to_value(it.value());
    return tinygltf::Value(std::move(o));
  }
  return tinygltf::Value();
}

// What tinygltf parses in place of a buffer's or image's data: one byte, never used.
const char* kStandInBuffer = "data:application/octet-stream;base64,AA==";
const char* kStandInImage = "data:image/png;base64,AA==";

// Every index in the document names an object that exists (the validator's
// "unresolved reference"), used or not: a dangling index is a broken file.
void check_references(const json& doc) {
  auto size = [&](const char* list) { auto it = doc.find(list); return it == doc.end() ? size_t(0) : it->size(); };
  auto ref = [&](const json& v, const char* list, const std::string& where) {
    if (!v.is_number_unsigned() && !v.is_number_integer()) return;
    const uint64_t i = v.get<uint64_t>();
    if (i >= size(list))
      fail(ErrorKind::Input, where + ": " + list + "[" + std::to_string(i) + "] does not exist (the file has " +
                                 std::to_string(size(list)) + ")");
  };
  auto member = [&](const json& o, const char* key, const char* list, const std::string& where) {
    auto it = o.find(key);
    if (it != o.end()) ref(*it, list, where + "." + key);
  };
  auto each = [&](const char* list, auto&& check) {
    auto it = doc.find(list);
    if (it == doc.end()) return;
    for (size_t i = 0; i < it->size(); ++i) check((*it)[i], std::string(list) + "[" + std::to_string(i) + "]");
  };
  member(doc, "scene", "scenes", "");
  each("accessors", [&](const json& a, const std::string& w) {
    member(a, "bufferView", "bufferViews", w);
    if (a.contains("sparse")) {
      member(a["sparse"]["indices"], "bufferView", "bufferViews", w + ".sparse.indices");
      member(a["sparse"]["values"], "bufferView", "bufferViews", w + ".sparse.values");
    }
  });
  each("bufferViews", [&](const json& v, const std::string& w) { member(v, "buffer", "buffers", w); });
  each("images", [&](const json& i, const std::string& w) { member(i, "bufferView", "bufferViews", w); });
  each("textures", [&](const json& t, const std::string& w) {
    member(t, "source", "images", w);
    member(t, "sampler", "samplers", w);
  });
  each("meshes", [&](const json& m, const std::string& w) {
    for (size_t p = 0; p < m["primitives"].size(); ++p) {
      const json& prim = m["primitives"][p];
      const std::string pw = w + ".primitives[" + std::to_string(p) + "]";
      member(prim, "indices", "accessors", pw);
      member(prim, "material", "materials", pw);
      for (auto it = prim["attributes"].begin(); it != prim["attributes"].end(); ++it)
        ref(*it, "accessors", pw + ".attributes." + printable(it.key()));
    }
  });
  each("nodes", [&](const json& n, const std::string& w) {
    member(n, "mesh", "meshes", w);
    member(n, "camera", "cameras", w);
    member(n, "skin", "skins", w);
    if (n.contains("children"))
      for (size_t c = 0; c < n["children"].size(); ++c) ref(n["children"][c], "nodes", w + ".children[" + std::to_string(c) + "]");
  });
  each("scenes", [&](const json& s, const std::string& w) {
    if (s.contains("nodes"))
      for (size_t c = 0; c < s["nodes"].size(); ++c) ref(s["nodes"][c], "nodes", w + ".nodes[" + std::to_string(c) + "]");
  });
}

// The scene-folder rule for every external URI, used or not, before anything is read:
// an absolute path, a URL or an escape is refused by name.
void check_uris(const json& doc) {
  for (const char* list : {"buffers", "images"}) {
    auto it = doc.find(list);
    if (it == doc.end()) continue;
    for (size_t i = 0; i < it->size(); ++i) {
      auto uri = (*it)[i].find("uri");
      if (uri != (*it)[i].end() && !is_data_uri(uri->get<std::string>()))
        check_external_uri(uri->get<std::string>(), std::string(list) + "[" + std::to_string(i) + "].uri");
    }
  }
}

// The buffers' uris and lengths, each replaced by a 1-byte stand-in (the loader reads them itself).
void set_aside_buffers(json& doc, DocumentSide& side) {
  if (!doc.contains("buffers")) return;
  for (json& b : doc["buffers"]) {
    DocumentSide::BufferSource s;
    s.byte_length = b["byteLength"].get<uint64_t>();
    if (b.contains("uri")) {
      s.has_uri = true;
      s.uri = b["uri"].get<std::string>();
    }
    side.buffers.push_back(std::move(s));
    b["uri"] = kStandInBuffer;
    b["byteLength"] = 1;
  }
}

// The images' sources, each replaced by a stand-in uri (decoded by the loader, not tinygltf).
void set_aside_images(json& doc, DocumentSide& side) {
  if (!doc.contains("images")) return;
  for (json& i : doc["images"]) {
    DocumentSide::ImageSource s;
    if (i.contains("uri")) s.uri = i["uri"].get<std::string>();
    if (i.contains("bufferView")) s.buffer_view = i["bufferView"].get<int>();
    if (i.contains("mimeType")) s.mime_type = i["mimeType"].get<std::string>();
    side.images.push_back(std::move(s));
    i.erase("bufferView");
    i.erase("mimeType");
    i["uri"] = kStandInImage;
  }
}

// Accessors of a type or componentType glTF has not: noted, and made valid for tinygltf.
void set_aside_accessor_types(json& doc, DocumentSide& side) {
  if (!doc.contains("accessors")) return;
  for (size_t k = 0; k < doc["accessors"].size(); ++k) {
    json& a = doc["accessors"][k];
    const std::string type = a["type"].get<std::string>();
    const uint64_t component = a["componentType"].get<uint64_t>();
    if (!valid_accessor_type(type)) {
      side.unusable_accessors[k] = "type " + quoted(type) + " is not a glTF accessor type";
      a["type"] = "SCALAR";
    } else if (!valid_component_type(component)) {
      side.unusable_accessors[k] = "componentType " + std::to_string(component) + " is not a glTF component type";
      a["componentType"] = 5126;
    }
  }
}

// The primitives' index accessors, taken out (restored onto the model afterwards).
void set_aside_indices(json& doc, DocumentSide& side) {
  if (!doc.contains("meshes")) return;
  for (json& m : doc["meshes"]) {
    side.primitive_indices.emplace_back();
    for (json& p : m["primitives"]) {
      side.primitive_indices.back().push_back(p.contains("indices") ? p["indices"].get<int>() : -1);
      p.erase("indices");  // tinygltf refuses an index accessor without a bufferView; read as zeros here
    }
  }
}

}  // namespace

std::string unusable_reason(const tinygltf::ExtensionMap& extensions) {
  auto it = extensions.find(kUnusable);
  return it != extensions.end() && it->second.IsString() ? it->second.Get<std::string>() : std::string();
}

NormalizedDocument normalize_document(const char* text, size_t size) {
  json doc = parse_json(text, size);
  if (!doc.is_object()) fail(ErrorKind::Input, "not a glTF file (JSON or GLB)");
  check_version(doc);
  check_schema(doc);
  check_references(doc);
  check_uris(doc);

  NormalizedDocument out;
  DocumentSide& side = out.side;
  auto ext = doc.find("extensions");
  if (ext != doc.end() && ext->is_object()) {
    auto common = ext->find("KHR_materials_common");
    if (common != ext->end() && common->is_array()) side.common_lights = to_value(*common);
  }
  set_aside_buffers(doc, side);
  set_aside_images(doc, side);
  set_aside_accessor_types(doc, side);
  set_aside_indices(doc, side);
  out.json = doc.dump();
  return out;
}

void restore(tinygltf::Model& model, const DocumentSide& side) {
  for (size_t m = 0; m < model.meshes.size() && m < side.primitive_indices.size(); ++m)
    for (size_t p = 0; p < model.meshes[m].primitives.size() && p < side.primitive_indices[m].size(); ++p)
      model.meshes[m].primitives[p].indices = side.primitive_indices[m][p];
  for (const auto& [index, why] : side.unusable_accessors)
    if (index < model.accessors.size()) model.accessors[index].extensions[kUnusable] = tinygltf::Value(why);
  for (size_t i = 0; i < model.images.size() && i < side.images.size(); ++i) {
    model.images[i].uri = side.images[i].uri;
    model.images[i].bufferView = side.images[i].buffer_view;
    model.images[i].mimeType = side.images[i].mime_type;
  }
  for (tinygltf::Buffer& b : model.buffers) {
    b.uri.clear();
    b.data.clear();
  }
  if (side.common_lights.IsArray()) model.extensions["KHR_materials_common"] = side.common_lights;
}

}  // namespace vkphong
