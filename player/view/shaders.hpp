#pragma once
/// \file shaders.hpp
/// GLSL 3.30 core sources of the player's four programs (food, solid, points, overlay).

namespace np::view::shaders {

extern const char* const kFoodVertex;
extern const char* const kFoodFragment;
extern const char* const kSolidVertex;
extern const char* const kSolidFragment;
extern const char* const kPointVertex;
extern const char* const kPointFragment;
extern const char* const kOverlayVertex;
extern const char* const kOverlayFragment;

}  // namespace np::view::shaders
