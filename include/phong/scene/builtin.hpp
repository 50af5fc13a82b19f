// The built-in default scene, used when the command line is given no scene file.
#pragma once

#include "phong/scene/scene.hpp"

#include <string_view>

namespace phong {

std::string_view builtin_scene_text();
Scene builtin_scene();

}  // namespace phong
