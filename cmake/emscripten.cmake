# Emscripten builds (scripts/build-web.sh): nlohmann-json is header-only; em++ must not see the
# libc headers would shadow emscripten's), so only the nlohmann folder is linked into a
# build-directory include folder.
find_path(PHONG_NLOHMANN_JSON_DIR nlohmann/json.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH
          NO_DEFAULT_PATH)
if(NOT PHONG_NLOHMANN_JSON_DIR)
  message(FATAL_ERROR "nlohmann/json.hpp not found (Debian: nlohmann-json3-dev)")
endif()
set(phong_json_include ${CMAKE_BINARY_DIR}/host-include)
file(MAKE_DIRECTORY ${phong_json_include})
file(CREATE_LINK ${PHONG_NLOHMANN_JSON_DIR}/nlohmann ${phong_json_include}/nlohmann SYMBOLIC)
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json INTERFACE ${phong_json_include})

# Emscripten 3.1.6's libc++ (LLVM 14) has no floating-point std::from_chars nor to_chars, which the model
# loaders and the report module use; every translation unit sees the stand-in of web/compat (a no-op where the
# library has its own).
add_compile_options("SHELL:-include ${PROJECT_SOURCE_DIR}/web/compat/charconv_float.hpp")
