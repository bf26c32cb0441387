#pragma once
// GLSL 3.30 core sources of the renderer's four programs. Attribute locations are bound by name
// before linking (see kAttrib*), so the sources carry no layout qualifiers.
namespace gs::render::shaders {

enum Attrib : unsigned {
    kAttribPosition = 0,
    kAttribNormal = 1, // lit
    kAttribOther = 1,  // line: the segment's other end
    kAttribCorner = 1, // marker: quad corner in [-1, 1]^2
    kAttribOffset = 2, // line: signed half width, px
    kAttribSize = 2,   // marker: diameter and rim, px
    kAttribColour = 3, // line, marker
};

/// Boxes: directional key light + ambient + a faint headlight so unlit faces keep contrast.
extern const char* const kLitVertex;
extern const char* const kLitFragment;
/// Floor, grid lines and planar shadows: one uniform colour.
extern const char* const kFlatVertex;
extern const char* const kFlatFragment;
/// Line ribbons of constant screen width.
extern const char* const kLineVertex;
extern const char* const kLineFragment;
/// Round markers of constant screen size with a darker rim.
extern const char* const kMarkerVertex;
extern const char* const kMarkerFragment;

} // namespace gs::render::shaders
