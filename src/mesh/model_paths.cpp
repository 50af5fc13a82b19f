// Paths inside model files (model_paths.hpp).
#include "phong/mesh/model_paths.hpp"

#include <algorithm>
#include <string>
#include <system_error>

namespace phong {
namespace {

namespace fs = std::filesystem;

// Absolute, with every symlink of the part that exists followed: where an open would land.
// Empty when that cannot be told (a symlink loop, a folder that may not be searched).
std::optional<fs::path> resolved(const fs::path& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  if (ec) return std::nullopt;
  fs::path canonical = fs::weakly_canonical(absolute, ec);
  if (ec) return std::nullopt;
  return canonical;
}

bool is_inside(const fs::path& path, const fs::path& folder) {
  const fs::path relative = path.lexically_relative(folder);
  return !relative.empty() && *relative.begin() != "..";
}

// `path` resolved, when inside policy.confine; shown is how messages name it.
Result<fs::path> confined(const fs::path& path, const std::string& shown, const fs::path& confine) {
  const std::optional<fs::path> folder = resolved(confine);
  if (!folder) return Error{"the confined folder \"" + confine.string() + "\" cannot be resolved"};
  const std::optional<fs::path> target = resolved(path);
  if (!target)
    return Error{shown + " cannot be resolved (a symlink loop or an unreadable folder); refused"};
  if (!is_inside(*target, *folder))
    return Error{shown + " resolves to \"" + target->string() +
                 "\", outside the confined folder \"" + folder->string() + "\"; refused"};
  return *target;
}

}  // namespace

Result<fs::path> resolve_model_reference(const fs::path& folder, std::string_view referenced,
                                         const ModelPathPolicy& policy) {
  if (referenced.empty()) return Error{"the path is empty"};
  if (referenced.find('\0') != std::string_view::npos)
    return Error{"\"" + std::string(referenced) + "\" holds a NUL character"};
  std::string text(referenced);
  std::replace(text.begin(), text.end(), '\\', '/');
  const fs::path written(text);
  const fs::path path = (written.is_absolute() ? written : folder / written).lexically_normal();
  if (!policy.confine) return path;
  return confined(path, "\"" + std::string(referenced) + "\"", *policy.confine);
}

std::optional<Error> refuse_model_file(const fs::path& path, const ModelPathPolicy& policy) {
  if (!policy.confine) return std::nullopt;
  auto checked = confined(path, "model file \"" + path.string() + "\"", *policy.confine);
  if (checked) return std::nullopt;
  return checked.error();
}

}  // namespace phong
