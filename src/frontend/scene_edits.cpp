// JSON-pointer edits of scene text. Errors and warnings of the reader are traced back to the edit
// that caused them by the pointer in their message ("scene.json /lights/0/diffuse: ...").
#include "phong/frontend/scene_edits.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace phong {

namespace {

using Json = nlohmann::ordered_json;

std::string describe(const Json& v) {
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array of " + std::to_string(v.size());
  return std::string("a ") + v.type_name();
}

// "/a/b~1c" -> {"a", "b/c"}; nullopt for a malformed pointer.
std::optional<std::vector<std::string>> tokens_of(const std::string& pointer) {
  try {
    Json::json_pointer p(pointer);
    std::vector<std::string> out;
    while (!p.empty()) {
      out.insert(out.begin(), p.back());
      p.pop_back();
    }
    return out;
  } catch (const Json::exception&) {
    return std::nullopt;
  }
}

std::string pointer_of(const std::vector<std::string>& tokens, std::size_t count) {
  Json::json_pointer p;
  for (std::size_t i = 0; i < count; ++i) p /= tokens[i];
  return p.to_string();
}

std::optional<std::size_t> array_index(const std::string& token) {
  if (token.empty() || token.size() > 9 || (token.size() > 1 && token[0] == '0'))
    return std::nullopt;
  for (char c : token)
    if (c < '0' || c > '9') return std::nullopt;
  return std::stoul(token);
}

// Applies one edit to doc; the reason on failure.
std::optional<std::string> apply_edit(Json& doc, const SceneEdit& edit) {
  auto tokens = tokens_of(edit.pointer);
  if (!tokens || tokens->empty())
    return "\"" + edit.pointer +
           "\" is not a JSON pointer to a value (like /materials/red/shininess)";
  Json value;
  try {
    value = Json::parse(edit.value_json);
  } catch (const Json::exception&) {
    return "the value \"" + edit.value_json +
           "\" is not JSON (a string needs its quotes: '/shading=\"flat\"')";
  }
  Json* here = &doc;
  for (std::size_t i = 0; i < tokens->size(); ++i) {
    const std::string& token = (*tokens)[i];
    bool last = i + 1 == tokens->size();
    std::string where = pointer_of(*tokens, i);
    if (where.empty()) where = "the scene";
    if (here->is_object()) {
      if (!here->contains(token)) {
        // A new material is a whole object: a missing one on the way is a typo, not a wish.
        bool may_create = last || pointer_of(*tokens, i) != "/materials";
        if (!may_create)
          return pointer_of(*tokens, i + 1) + " names nothing: the scene has no material \"" +
                 token + "\"";
        if (!last) (*here)[token] = Json::object();
      }
      if (last) {
        (*here)[token] = value;
        return std::nullopt;
      }
      here = &(*here)[token];
    } else if (here->is_array()) {
      auto index = token == "-" ? std::optional(here->size()) : array_index(token);
      if (!index) {
        // Not an index: the element whose "name" it is (a light by its name, "light 2" too).
        std::vector<std::size_t> named;
        for (std::size_t k = 0; k < here->size(); ++k) {
          const Json& element = (*here)[k];
          if (element.is_object() && element.contains("name") && element["name"] == token)
            named.push_back(k);
        }
        const bool digits =
            std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (named.size() > 1)
          return pointer_of(*tokens, i + 1) + " names nothing: " + where + " has " +
                 std::to_string(named.size()) + " elements named \"" + token + "\" (use an index)";
        if (named.empty() && !digits)  // digits ("07") get the indices below
          return pointer_of(*tokens, i + 1) + " names nothing: " + where +
                 " has no element named \"" + token + "\"";
        if (named.size() == 1) index = named[0];
      }
      if (!index || *index > here->size() || (*index == here->size() && !last))
        return pointer_of(*tokens, i + 1) + " names nothing: " + where + " is " + describe(*here) +
               (here->empty() ? "" : " (indices 0 to " + std::to_string(here->size() - 1) + ")");
      if (last) {
        if (*index == here->size())
          here->push_back(value);
        else
          (*here)[*index] = value;
        return std::nullopt;
      }
      here = &(*here)[*index];
    } else {
      return pointer_of(*tokens, i + 1) + " names nothing: " + where + " is " + describe(*here);
    }
  }
  return std::nullopt;
}

// Whether message (from the reader: "name /pointer: reason") is about the edited place.
bool is_about(const std::string& message, const std::string& name, const SceneEdit& edit) {
  std::string at = name + " " + edit.pointer;
  if (message.rfind(at + ":", 0) == 0 || message.rfind(at + "/", 0) == 0) return true;
  // A warning at a created parent ("/camera/fovy" for "/camera/fovy/x") is about the edit too.
  auto tokens = tokens_of(edit.pointer);
  if (!tokens) return false;
  for (std::size_t n = tokens->size(); n-- > 1;)
    if (message.rfind(name + " " + pointer_of(*tokens, n) + ": unknown key", 0) == 0) return true;
  return false;
}

}  // namespace

Result<SceneEdit> parse_scene_edit(std::string_view text, std::string_view flag) {
  std::string argument = std::string(flag) + " " + std::string(text);
  auto equals = text.find('=');
  if (equals == std::string_view::npos || equals == 0)
    return Error{argument + ": expected POINTER=VALUE, e.g. /materials/red/shininess=64"};
  SceneEdit edit{std::string(text.substr(0, equals)), std::string(text.substr(equals + 1)),
                 argument};
  if (edit.pointer.front() != '/' || !tokens_of(edit.pointer))
    return Error{argument + ": \"" + edit.pointer +
                 "\" is not a JSON pointer (like /lights/0/diffuse)"};
  if (!Json::accept(edit.value_json))
    return Error{argument + ": the value \"" + edit.value_json +
                 "\" is not JSON (numbers as 64, vectors as [1,0,0], names in quotes: '\"flat\"')"};
  return edit;
}

Result<std::string> apply_scene_edits(std::string_view scene_text, const std::string& name,
                                      const std::vector<SceneEdit>& edits) {
  Json doc;
  try {
    doc = Json::parse(scene_text);
  } catch (const Json::exception&) {
    return Error{name + ": is not JSON; read it without edits for the place of the mistake"};
  }
  for (const SceneEdit& edit : edits)
    if (auto problem = apply_edit(doc, edit)) return Error{edit.argument + ": " + *problem};
  return doc.dump(2);
}

Result<Scene> parse_scene_with_edits(std::string_view scene_text, const std::string& name,
                                     const std::filesystem::path& base_dir,
                                     const std::vector<SceneEdit>& edits,
                                     const SceneLimits& limits) {
  if (edits.empty()) return parse_scene(scene_text, name, base_dir, limits);
  auto text = apply_scene_edits(scene_text, name, edits);
  if (!text) return text.error();
  auto scene = parse_scene(text.value(), name, base_dir, limits);
  if (!scene) {
    const std::string& message = scene.error().message;
    for (const SceneEdit& edit : edits)
      if (is_about(message, name, edit)) return Error{edit.argument + ": " + message};
    if (edits.size() == 1) return Error{edits.front().argument + ": " + message};
    return Error{"with the values set on the command line: " + message};
  }
  // What the user set explicitly and the reader ignored is a mistake to report, not to warn.
  for (const std::string& warning : scene.value().warnings)
    for (const SceneEdit& edit : edits)
      if (is_about(warning, name, edit)) {
        std::string what = warning;
        const std::string unknown = ": unknown key, ignored";
        if (what.size() > unknown.size() &&
            what.compare(what.size() - unknown.size(), unknown.size(), unknown) == 0)
          what.replace(what.size() - unknown.size(), unknown.size(),
                       ": unknown key (the scene format has no such value)");
        return Error{edit.argument + ": " + what};
      }
  return scene;
}

Result<Scene> load_scene_with_edits(const std::filesystem::path& file,
                                    const std::vector<SceneEdit>& edits,
                                    const SceneLimits& limits) {
  auto unedited = load_scene(file, limits);
  if (!unedited || edits.empty()) return unedited;
  // load_scene has checked the file's size and syntax; read it again for its text.
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) return Error{file.string() + ": cannot read the scene file"};
  auto scene = parse_scene_with_edits(text.str(), file.string(), file.parent_path(), edits, limits);
  if (scene) scene.value().file = file;
  return scene;
}

}  // namespace phong
