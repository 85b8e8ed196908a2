// State stage: GL 1.x/2.1 types and enum values used by the lighting API (values from GL 2.1's
// gl.h), kept in namespace ffl::gl so the core library needs no GL header.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ffl {

using GLenum = std::uint32_t;
using GLboolean = std::uint8_t;
using GLint = std::int32_t;
using GLuint = std::uint32_t;
using GLsizei = std::int32_t;
using GLfloat = float;
using GLdouble = double;
using GLubyte = std::uint8_t;
using GLbyte = std::int8_t;
using GLshort = std::int16_t;
using GLbitfield = std::uint32_t;

namespace gl {
// Errors (GL 2.1 table 2.3)
inline constexpr GLenum NO_ERROR = 0;
inline constexpr GLenum INVALID_ENUM = 0x0500;
inline constexpr GLenum INVALID_VALUE = 0x0501;
inline constexpr GLenum INVALID_OPERATION = 0x0502;
inline constexpr GLenum STACK_OVERFLOW = 0x0503;
inline constexpr GLenum STACK_UNDERFLOW = 0x0504;
inline constexpr GLenum OUT_OF_MEMORY = 0x0505;

// Capabilities
inline constexpr GLenum LIGHTING = 0x0B50;
inline constexpr GLenum LIGHT0 = 0x4000;  // GL_LIGHTi = LIGHT0 + i (GL reserves 0x4000..0x4FFF)
inline constexpr GLenum LIGHT1 = 0x4001;
inline constexpr GLenum LIGHT2 = 0x4002;
inline constexpr GLenum LIGHT3 = 0x4003;
inline constexpr GLenum LIGHT4 = 0x4004;
inline constexpr GLenum LIGHT5 = 0x4005;
inline constexpr GLenum LIGHT6 = 0x4006;
inline constexpr GLenum LIGHT7 = 0x4007;
inline constexpr GLenum NORMALIZE = 0x0BA1;
inline constexpr GLenum RESCALE_NORMAL = 0x803A;
inline constexpr GLenum COLOR_MATERIAL = 0x0B57;
inline constexpr GLenum CULL_FACE = 0x0B44;
inline constexpr GLenum DEPTH_TEST = 0x0B71;
inline constexpr GLenum SCISSOR_TEST = 0x0C11;
inline constexpr GLenum POLYGON_OFFSET_POINT = 0x2A01;
inline constexpr GLenum POLYGON_OFFSET_LINE = 0x2A02;
inline constexpr GLenum POLYGON_OFFSET_FILL = 0x8037;

// Rasterisation and per-fragment state (GL 2.1 tables 6.13, 6.14 and 6.17-6.19)
inline constexpr GLenum NEVER = 0x0200;  // glDepthFunc: NEVER .. ALWAYS are 0x0200 .. 0x0207
inline constexpr GLenum LESS = 0x0201;
inline constexpr GLenum ALWAYS = 0x0207;
inline constexpr GLenum POINT = 0x1B00;
inline constexpr GLenum LINE = 0x1B01;
inline constexpr GLenum FILL = 0x1B02;
inline constexpr GLenum POINT_SIZE = 0x0B11;
inline constexpr GLenum LINE_WIDTH = 0x0B21;
inline constexpr GLenum POLYGON_MODE = 0x0B40;
inline constexpr GLenum CULL_FACE_MODE = 0x0B45;
inline constexpr GLenum DEPTH_WRITEMASK = 0x0B72;
inline constexpr GLenum DEPTH_FUNC = 0x0B74;
inline constexpr GLenum DEPTH_CLEAR_VALUE = 0x0B73;
inline constexpr GLenum SCISSOR_BOX = 0x0C10;
inline constexpr GLenum POLYGON_OFFSET_FACTOR = 0x8038;
inline constexpr GLenum POLYGON_OFFSET_UNITS = 0x2A00;

// glLight parameters
inline constexpr GLenum AMBIENT = 0x1200;
inline constexpr GLenum DIFFUSE = 0x1201;
inline constexpr GLenum SPECULAR = 0x1202;
inline constexpr GLenum POSITION = 0x1203;
inline constexpr GLenum SPOT_DIRECTION = 0x1204;
inline constexpr GLenum SPOT_EXPONENT = 0x1205;
inline constexpr GLenum SPOT_CUTOFF = 0x1206;
inline constexpr GLenum CONSTANT_ATTENUATION = 0x1207;
inline constexpr GLenum LINEAR_ATTENUATION = 0x1208;
inline constexpr GLenum QUADRATIC_ATTENUATION = 0x1209;

// glMaterial parameters and faces
inline constexpr GLenum EMISSION = 0x1600;
inline constexpr GLenum SHININESS = 0x1601;
inline constexpr GLenum AMBIENT_AND_DIFFUSE = 0x1602;
inline constexpr GLenum COLOR_INDEXES = 0x1603;
inline constexpr GLenum FRONT = 0x0404;
inline constexpr GLenum BACK = 0x0405;
inline constexpr GLenum FRONT_AND_BACK = 0x0408;

// glLightModel
inline constexpr GLenum LIGHT_MODEL_LOCAL_VIEWER = 0x0B51;
inline constexpr GLenum LIGHT_MODEL_TWO_SIDE = 0x0B52;
inline constexpr GLenum LIGHT_MODEL_AMBIENT = 0x0B53;
inline constexpr GLenum LIGHT_MODEL_COLOR_CONTROL = 0x81F8;
inline constexpr GLenum SINGLE_COLOR = 0x81F9;
inline constexpr GLenum SEPARATE_SPECULAR_COLOR = 0x81FA;

// Shading, facing
inline constexpr GLenum FLAT = 0x1D00;
inline constexpr GLenum SMOOTH = 0x1D01;
inline constexpr GLenum CW = 0x0900;
inline constexpr GLenum CCW = 0x0901;

// Matrices
inline constexpr GLenum MODELVIEW = 0x1700;
inline constexpr GLenum PROJECTION = 0x1701;
inline constexpr GLenum TEXTURE = 0x1702;

// Primitives
inline constexpr GLenum POINTS = 0x0000;
inline constexpr GLenum LINES = 0x0001;
inline constexpr GLenum LINE_LOOP = 0x0002;
inline constexpr GLenum LINE_STRIP = 0x0003;
inline constexpr GLenum TRIANGLES = 0x0004;
inline constexpr GLenum TRIANGLE_STRIP = 0x0005;
inline constexpr GLenum TRIANGLE_FAN = 0x0006;
inline constexpr GLenum QUADS = 0x0007;
inline constexpr GLenum QUAD_STRIP = 0x0008;
inline constexpr GLenum POLYGON = 0x0009;

// glGet names
inline constexpr GLenum CURRENT_COLOR = 0x0B00;
inline constexpr GLenum CURRENT_NORMAL = 0x0B02;
inline constexpr GLenum SHADE_MODEL = 0x0B54;
inline constexpr GLenum COLOR_MATERIAL_FACE = 0x0B55;
inline constexpr GLenum COLOR_MATERIAL_PARAMETER = 0x0B56;
inline constexpr GLenum FRONT_FACE = 0x0B46;
inline constexpr GLenum MATRIX_MODE = 0x0BA0;
inline constexpr GLenum MODELVIEW_STACK_DEPTH = 0x0BA3;
inline constexpr GLenum PROJECTION_STACK_DEPTH = 0x0BA4;
inline constexpr GLenum TEXTURE_STACK_DEPTH = 0x0BA5;
inline constexpr GLenum MODELVIEW_MATRIX = 0x0BA6;
inline constexpr GLenum PROJECTION_MATRIX = 0x0BA7;
inline constexpr GLenum TEXTURE_MATRIX = 0x0BA8;
inline constexpr GLenum MAX_LIGHTS = 0x0D31;
inline constexpr GLenum MAX_MODELVIEW_STACK_DEPTH = 0x0D36;
inline constexpr GLenum MAX_PROJECTION_STACK_DEPTH = 0x0D38;
inline constexpr GLenum MAX_TEXTURE_STACK_DEPTH = 0x0D39;
inline constexpr GLenum VIEWPORT = 0x0BA2;
inline constexpr GLenum COLOR_CLEAR_VALUE = 0x0C22;

// Display lists (GL 2.1 section 5.4) and the types glCallLists reads
inline constexpr GLenum COMPILE = 0x1300;
inline constexpr GLenum COMPILE_AND_EXECUTE = 0x1301;
inline constexpr GLenum LIST_MODE = 0x0B30;
inline constexpr GLenum MAX_LIST_NESTING = 0x0B31;
inline constexpr GLenum LIST_BASE = 0x0B32;
inline constexpr GLenum LIST_INDEX = 0x0B33;
inline constexpr GLenum BYTE = 0x1400;
inline constexpr GLenum UNSIGNED_BYTE = 0x1401;
inline constexpr GLenum SHORT = 0x1402;
inline constexpr GLenum UNSIGNED_SHORT = 0x1403;
inline constexpr GLenum INT = 0x1404;
inline constexpr GLenum UNSIGNED_INT = 0x1405;
inline constexpr GLenum FLOAT = 0x1406;
inline constexpr GLenum TWO_BYTES = 0x1407;    // GL_2_BYTES
inline constexpr GLenum THREE_BYTES = 0x1408;  // GL_3_BYTES
inline constexpr GLenum FOUR_BYTES = 0x1409;   // GL_4_BYTES

// glPushAttrib groups (GL 2.1 table 6.x "attribute" column) and their stack
inline constexpr GLbitfield CURRENT_BIT = 0x0001;
inline constexpr GLbitfield POINT_BIT = 0x0002;
inline constexpr GLbitfield LINE_BIT = 0x0004;
inline constexpr GLbitfield POLYGON_BIT = 0x0008;
inline constexpr GLbitfield LIGHTING_BIT = 0x0040;
inline constexpr GLbitfield VIEWPORT_BIT = 0x0800;
inline constexpr GLbitfield SCISSOR_BIT = 0x00080000;
inline constexpr GLbitfield TRANSFORM_BIT = 0x1000;
inline constexpr GLbitfield ENABLE_BIT = 0x2000;
inline constexpr GLbitfield ALL_ATTRIB_BITS = 0xFFFFFFFF;
inline constexpr GLenum ATTRIB_STACK_DEPTH = 0x0BB0;
inline constexpr GLenum MAX_ATTRIB_STACK_DEPTH = 0x0D35;

// glClear bits
inline constexpr GLbitfield DEPTH_BUFFER_BIT = 0x0100;
inline constexpr GLbitfield STENCIL_BUFFER_BIT = 0x0400;
inline constexpr GLbitfield COLOR_BUFFER_BIT = 0x4000;
}  // namespace gl

// How many values glLight, glMaterial and glLightModel read for `pname`; 0 for a name they
// do not take.
int light_param_count(GLenum pname);
int material_param_count(GLenum pname);
int light_model_param_count(GLenum pname);

// Name <-> value lookups for call scripts and messages ("GL_LIGHT3", "GL_INVALID_VALUE").
// GL_LIGHTi is accepted for any i in 0..4095.
std::optional<GLenum> enum_from_name(std::string_view name);
// The canonical name of an error code or enum; "0x1234" when unknown.
std::string enum_name(GLenum value);

}  // namespace ffl
