#pragma once
/// \file shaders.hpp
/// GLSL 3.30 core sources of the player's four programs (food, solid, spilled pieces, overlay).

namespace np::view::shaders {

/// Segments of one spilled piece's triangle strip (2 x (segments + 1) vertices).
inline constexpr int kPieceSegments = 6;

extern const char* const kFoodVertex;
extern const char* const kFoodFragment;
extern const char* const kSolidVertex;
extern const char* const kSolidFragment;
extern const char* const kPieceVertex;
extern const char* const kPieceFragment;
extern const char* const kOverlayVertex;
extern const char* const kOverlayFragment;

}  // namespace np::view::shaders
