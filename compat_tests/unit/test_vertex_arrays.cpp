// [arrays]: client vertex arrays (GL 2.1 section 2.8): every pointer type and its conversion,
// strides, the draws as the immediate-mode calls they stand for, interleaved formats, arrays in
// display lists, the client attribute stack, and errors (GL's, and reads past a script's bytes);
// texture unit 0's coordinates, and the elements glDrawElements's vertices name.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "ffl/capture.h"
#include "ffl/context.h"
#include "ffl/display_lists.h"
#include "ffl/gl.h"
#include "ffl/script.h"

using namespace ffl;

namespace {

struct Rig {
  Context ctx;
  Capture capture;
  CaptureListener listener{capture};
  DisplayListApi gl{ctx};
  Rig() { ctx.set_vertex_listener(&listener); }
  VertexArrays& va() { return gl.arrays(); }
};

float signed_normalized(double c, int bits) { return static_cast<float>((2 * c + 1) / (std::ldexp(1.0, bits) - 1)); }

}  // namespace

TEST_CASE("every pointer type converts as GL 2.1 table 2.9 says", "[arrays]") {
  Rig r;
  r.va().EnableClientState(r.gl, GL_VERTEX_ARRAY, true);
  r.va().EnableClientState(r.gl, GL_NORMAL_ARRAY, true);
  r.va().EnableClientState(r.gl, GL_COLOR_ARRAY, true);
  const std::int16_t positions16[] = {1, -2, 3};
  const std::int8_t normals8[] = {-128, 0, 127};
  const std::uint8_t colors8[] = {0, 128, 255};
  r.va().VertexPointer(r.gl, 3, GL_SHORT, 0, positions16);
  r.va().NormalPointer(r.gl, GL_BYTE, 0, normals8);
  r.va().ColorPointer(r.gl, 3, GL_UNSIGNED_BYTE, 0, colors8);
  REQUIRE(r.va().DrawArrays(r.gl, GL_POINTS, 0, 1).empty());
  REQUIRE(r.capture.vertices.size() == 1);
  const CapturedVertex& v = r.capture.vertices[0];
  CHECK(v.position == glm::vec4(1, -2, 3, 1));
  CHECK(v.normal.x == signed_normalized(-128, 8));  // exactly -1
  CHECK(v.normal.y == signed_normalized(0, 8));
  CHECK(v.normal.z == signed_normalized(127, 8));   // exactly 1
  CHECK(v.color == glm::vec4(0, 128 / 255.0f, 1, 1));

  // The rest of the types, one element each, with a colour of four components.
  const std::int32_t positions32[] = {4, 5};
  const double positions64[] = {0.25, 0.5, 0.75, 2};
  const std::int16_t normals16[] = {-32768, 100, 32767};
  const std::int32_t normals32[] = {0, -1, 2147483647};
  const double normals64[] = {0.1, 0.2, 0.3};
  const std::int8_t scolors[] = {-128, 0, 127, 127};
  const std::uint16_t us[] = {0, 65535, 32768, 65535};
  const std::int16_t ss[] = {-32768, 32767, 0, 32767};
  const std::uint32_t ui[] = {0u, 4294967295u, 2147483648u, 4294967295u};
  const std::int32_t si[] = {-2147483647 - 1, 2147483647, 0, 2147483647};
  const float fc[] = {0.1f, 0.2f, 0.3f, 0.4f};
  const double dc[] = {0.5, 0.6, 0.7, 0.8};
  r.capture = {};
  r.va().VertexPointer(r.gl, 2, GL_INT, 0, positions32);
  r.va().NormalPointer(r.gl, GL_SHORT, 0, normals16);
  r.va().ColorPointer(r.gl, 4, GL_BYTE, 0, scolors);
  r.va().ArrayElement(r.gl, 0);
  r.va().VertexPointer(r.gl, 4, 0x140A, 0, positions64);
  r.va().NormalPointer(r.gl, GL_INT, 0, normals32);
  r.va().ColorPointer(r.gl, 4, GL_UNSIGNED_SHORT, 0, us);
  r.gl.Begin(GL_POINTS);
  r.va().ArrayElement(r.gl, 0);
  r.va().NormalPointer(r.gl, 0x140A, 0, normals64);
  for (const auto& [type, data] : {std::pair<GLenum, const void*>{GL_SHORT, ss}, {GL_UNSIGNED_INT, ui}, {GL_INT, si},
                                   {GL_FLOAT, fc}, {0x140A, dc}}) {
    r.va().ColorPointer(r.gl, 4, type, 0, data);
    r.va().ArrayElement(r.gl, 0);
  }
  r.gl.End();
  CHECK(r.gl.GetError() == gl::NO_ERROR);
  REQUIRE(r.capture.vertices.size() == 6);
  const auto& c = r.capture.vertices;
  CHECK(c[0].position == glm::vec4(0.25f, 0.5f, 0.75f, 2));
  CHECK(c[0].normal == glm::vec3(signed_normalized(0, 32), signed_normalized(-1, 32), signed_normalized(2147483647, 32)));
  CHECK(c[0].color == glm::vec4(0, 1, 32768 / 65535.0f, 1));
  CHECK(c[1].color == glm::vec4(signed_normalized(-32768, 16), signed_normalized(32767, 16), signed_normalized(0, 16), 1));
  CHECK(c[2].color.y == 1.0f);
  CHECK(c[3].color.x == signed_normalized(-2147483648.0, 32));
  CHECK(c[4].color == glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  CHECK(c[5].color == glm::vec4(0.5f, 0.6f, 0.7f, 0.8f));
  CHECK(c[5].normal == glm::vec3(0.1f, 0.2f, 0.3f));
  // An element's glColor and glNormal stay current after it, as the calls they stand for do.
  CHECK(r.ctx.current_color() == glm::vec4(0.5f, 0.6f, 0.7f, 0.8f));
  CHECK(r.ctx.current_normal() == glm::vec3(0.1f, 0.2f, 0.3f));
}

TEST_CASE("glDrawArrays, glDrawElements, glDrawRangeElements and glMultiDrawArrays draw what immediate mode draws", "[arrays]") {
  struct Vertex {
    float position[3];
    float normal[3];
    std::uint8_t color[4];
  };
  const Vertex quad[] = {{{0, 0, 0}, {0, 0, 1}, {255, 0, 0, 255}},
                         {{1, 0, 0}, {0, 0.6f, 0.8f}, {0, 255, 0, 255}},
                         {{1, 1, 0}, {0.6f, 0, 0.8f}, {0, 0, 255, 128}},
                         {{0, 1, 0}, {0, 0, 1}, {255, 255, 0, 0}}};
  auto setup = [&](Rig& r) {
    for (GLenum a : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY}) r.va().EnableClientState(r.gl, a, true);
    r.va().VertexPointer(r.gl, 3, GL_FLOAT, sizeof(Vertex), quad[0].position);
    r.va().NormalPointer(r.gl, GL_FLOAT, sizeof(Vertex), quad[0].normal);
    r.va().ColorPointer(r.gl, 4, GL_UNSIGNED_BYTE, sizeof(Vertex), quad[0].color);
  };
  Rig immediate;
  immediate.gl.Begin(GL_TRIANGLE_FAN);
  for (const Vertex& v : quad) {
    immediate.gl.Normal3f(v.normal[0], v.normal[1], v.normal[2]);
    immediate.gl.Color4f(v.color[0] / 255.0f, v.color[1] / 255.0f, v.color[2] / 255.0f, v.color[3] / 255.0f);
    immediate.gl.Vertex4f(v.position[0], v.position[1], v.position[2], 1);
  }
  immediate.gl.End();
  auto same = [&](const Rig& r) {
    REQUIRE(r.capture.vertices.size() == 4);
    REQUIRE(r.capture.primitives.size() == 1);
    CHECK(r.capture.primitives[0].mode == GL_TRIANGLE_FAN);
    for (size_t i = 0; i < 4; ++i) {
      CHECK(r.capture.vertices[i].position == immediate.capture.vertices[i].position);
      CHECK(r.capture.vertices[i].normal == immediate.capture.vertices[i].normal);
      CHECK(r.capture.vertices[i].color == immediate.capture.vertices[i].color);
    }
  };
  Rig arrays, elements, range, multi;
  setup(arrays);
  CHECK(arrays.va().DrawArrays(arrays.gl, GL_TRIANGLE_FAN, 0, 4).empty());
  same(arrays);
  setup(elements);
  const std::uint16_t order[] = {0, 1, 2, 3};
  CHECK(elements.va().DrawElements(elements.gl, GL_TRIANGLE_FAN, 4, GL_UNSIGNED_SHORT, order).empty());
  same(elements);
  setup(range);
  const std::uint32_t order32[] = {0, 1, 2, 3};
  CHECK(range.va().DrawRangeElements(range.gl, GL_TRIANGLE_FAN, 0, 3, 4, GL_UNSIGNED_INT, order32).empty());
  same(range);
  setup(multi);
  const GLint first[] = {0, 2};
  const GLsizei count[] = {2, 2};
  CHECK(multi.va().MultiDrawArrays(multi.gl, GL_LINES, first, count, 2).empty());
  CHECK(multi.capture.primitives.size() == 2);
  CHECK(multi.capture.vertices.size() == 4);
  CHECK(multi.gl.GetError() == gl::NO_ERROR);
}

TEST_CASE("glInterleavedArrays sets the arrays of each format in GL 2.1 table 2.5", "[arrays]") {
  Rig r;
  // C4UB_V3F: four unsigned bytes of colour, then three floats.
  struct C4ubV3f {
    std::uint8_t c[4];
    float v[3];
  } c4ub[] = {{{255, 0, 0, 255}, {1, 2, 3}}, {{0, 255, 0, 255}, {4, 5, 6}}};
  r.va().InterleavedArrays(r.gl, GL_C4UB_V3F, 0, c4ub);
  CHECK(r.va().IsEnabled(GL_COLOR_ARRAY));
  CHECK_FALSE(r.va().IsEnabled(GL_NORMAL_ARRAY));
  r.va().DrawArrays(r.gl, GL_POINTS, 0, 2);
  REQUIRE(r.capture.vertices.size() == 2);
  CHECK(r.capture.vertices[1].position == glm::vec4(4, 5, 6, 1));
  CHECK(r.capture.vertices[1].color == glm::vec4(0, 1, 0, 1));
  // T2F_C4F_N3F_V3F: texture coordinates skipped, then colour, normal, vertex.
  const float t2c4n3v3[] = {9, 9, 0.1f, 0.2f, 0.3f, 0.4f, 0, 1, 0, 7, 8, 9};
  r.capture = {};
  r.va().InterleavedArrays(r.gl, GL_T2F_C4F_N3F_V3F, 0, t2c4n3v3);
  r.va().DrawArrays(r.gl, GL_POINTS, 0, 1);
  REQUIRE(r.capture.vertices.size() == 1);
  CHECK(r.capture.vertices[0].position == glm::vec4(7, 8, 9, 1));
  CHECK(r.capture.vertices[0].normal == glm::vec3(0, 1, 0));
  CHECK(r.capture.vertices[0].color == glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  // V2F disables the colour and normal arrays.
  const float v2f[] = {1, 2};
  r.va().InterleavedArrays(r.gl, GL_V2F, 0, v2f);
  CHECK_FALSE(r.va().IsEnabled(GL_COLOR_ARRAY));
  r.va().InterleavedArrays(r.gl, 0x1234, 0, v2f);
  CHECK(r.gl.GetError() == gl::INVALID_ENUM);
}

TEST_CASE("a draw inside a display list is compiled with its data; client state is not compiled", "[arrays][lists]") {
  Rig r;
  float positions[] = {1, 2, 3};
  r.va().EnableClientState(r.gl, GL_VERTEX_ARRAY, true);
  r.va().VertexPointer(r.gl, 3, GL_FLOAT, 0, positions);
  r.gl.NewList(1, gl::COMPILE);
  r.va().DrawArrays(r.gl, GL_POINTS, 0, 1);
  r.va().EnableClientState(r.gl, GL_VERTEX_ARRAY, false);  // runs at once, not recorded
  r.gl.EndList();
  CHECK(r.capture.vertices.empty());
  CHECK_FALSE(r.va().IsEnabled(GL_VERTEX_ARRAY));
  positions[0] = 99;
  r.gl.CallList(1);
  REQUIRE(r.capture.vertices.size() == 1);
  CHECK(r.capture.vertices[0].position.x == 1);  // the data as compiled
}

TEST_CASE("the client attribute stack and vertex-array errors are GL's", "[arrays]") {
  Rig r;
  const float p[] = {0, 0, 0};
  r.va().VertexPointer(r.gl, 3, GL_FLOAT, 0, p);
  r.va().PushClientAttrib(r.gl, GL_CLIENT_VERTEX_ARRAY_BIT);
  r.va().EnableClientState(r.gl, GL_VERTEX_ARRAY, true);
  r.va().VertexPointer(r.gl, 2, GL_SHORT, 4, nullptr);
  r.va().PopClientAttrib(r.gl);
  CHECK_FALSE(r.va().IsEnabled(GL_VERTEX_ARRAY));
  CHECK(r.gl.GetError() == gl::NO_ERROR);
  r.va().PopClientAttrib(r.gl);
  CHECK(r.gl.GetError() == gl::STACK_UNDERFLOW);
  for (int i = 0; i < VertexArrays::kMaxClientAttribDepth; ++i) r.va().PushClientAttrib(r.gl, GL_CLIENT_ALL_ATTRIB_BITS);
  CHECK(r.gl.GetError() == gl::NO_ERROR);
  r.va().PushClientAttrib(r.gl, GL_CLIENT_ALL_ATTRIB_BITS);
  CHECK(r.gl.GetError() == gl::STACK_OVERFLOW);

  r.va().VertexPointer(r.gl, 1, GL_FLOAT, 0, p);
  CHECK(r.gl.GetError() == gl::INVALID_VALUE);
  r.va().VertexPointer(r.gl, 3, GL_UNSIGNED_BYTE, 0, p);
  CHECK(r.gl.GetError() == gl::INVALID_ENUM);
  r.va().NormalPointer(r.gl, GL_FLOAT, -4, p);
  CHECK(r.gl.GetError() == gl::INVALID_VALUE);
  r.va().ColorPointer(r.gl, 2, GL_FLOAT, 0, p);
  CHECK(r.gl.GetError() == gl::INVALID_VALUE);
  r.va().EnableClientState(r.gl, GL_TEXTURE_COORD_ARRAY, true);  // accepted, not read
  CHECK(r.gl.GetError() == gl::NO_ERROR);
  r.va().EnableClientState(r.gl, GL_LIGHTING, true);
  CHECK(r.gl.GetError() == gl::INVALID_ENUM);
  r.va().DrawArrays(r.gl, 0x1234, 0, 1);
  CHECK(r.gl.GetError() == gl::INVALID_ENUM);
  r.va().DrawArrays(r.gl, GL_POINTS, 0, -1);
  CHECK(r.gl.GetError() == gl::INVALID_VALUE);
  // 2^31 indices: GL_OUT_OF_MEMORY before anything is read.
  r.va().DrawElements(r.gl, GL_POINTS, 2147483647, GL_UNSIGNED_INT, p);
  CHECK(r.gl.GetError() == gl::OUT_OF_MEMORY);
  r.va().DrawElements(r.gl, GL_POINTS, 1, GL_FLOAT, p);
  CHECK(r.gl.GetError() == gl::INVALID_ENUM);
  r.va().DrawRangeElements(r.gl, GL_POINTS, 5, 4, 1, GL_UNSIGNED_INT, p);
  CHECK(r.gl.GetError() == gl::INVALID_VALUE);
  CHECK(r.capture.vertices.empty());
}

TEST_CASE("vertex arrays in call scripts, from {...} arrays and apitrace blobs, with reads bounded", "[arrays][script]") {
  const char* text = R"(
    glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, {0, 0, 0,  1, 0, 0,  1, 1, 0,  0, 1, 0});
    glNormalPointer(GL_BYTE, 0, {0, 0, 127,  0, 0, 127,  0, 0, 127,  0, 0, 127});
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, {0, 1, 2, 0, 2, 3});
    glDrawArrays(GL_QUADS, 0, 4);
    glBegin(GL_POINTS); glArrayElement(2); glEnd();
    glMultiDrawArrays(GL_POINTS, {0, 3}, {1, 1}, 2);
    glTexCoordPointer(2, GL_FLOAT, 0, NULL);
  )";
  const ParseResult parsed = parse_script(text, "arrays.glc");
  REQUIRE_FALSE(parsed.error);
  CHECK(parsed.notes.empty());
  Context ctx;
  Capture capture;
  CaptureListener listener(capture);
  ctx.set_vertex_listener(&listener);
  const ReplayResult r = replay(parsed.script, ctx);
  REQUIRE_FALSE(r.error);
  CHECK(r.warnings.empty());
  CHECK(capture.vertices.size() == 6 + 4 + 1 + 2);
  CHECK(capture.vertices[2].position == glm::vec4(1, 1, 0, 1));
  CHECK(capture.vertices[2].normal.z == 1.0f);

  auto error_of = [](const char* script) {
    const ParseResult p = parse_script(script, "bad.glc");
    REQUIRE_FALSE(p.error);
    Context c;
    const ReplayResult result = replay(p.script, c);
    return result.error ? result.error->format() : std::string("no error");
  };
  CHECK(error_of("glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(3, GL_FLOAT, 0, {0, 0, 0, 1, 0, 0});\n"
                 "glDrawArrays(GL_POINTS, 0, 3);") ==
        "bad.glc:2:1: error: glDrawArrays reads element 2 of the vertex array, past the 24 bytes the script gave it");
  CHECK(error_of("glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(3, GL_FLOAT, 0, {0, 0, 0});\n"
                 "glDrawElements(GL_POINTS, 2, GL_UNSIGNED_SHORT, {0});") ==
        "bad.glc:2:1: error: glDrawElements reads 2 indices, past the 2 bytes the script gave");
  CHECK(error_of("glVertexPointer(3, GL_FLOAT, 0, 16);") ==
        "bad.glc:1:33: error: glVertexPointer: a buffer offset (vertex buffer objects are not modelled)");
}

TEST_CASE("vertex arrays through the C API, and glIsEnabled of the arrays", "[arrays][capi]") {
  FflContext* context = fflCreateContext(8);
  fflMakeCurrent(context);
  const GLfloat positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const GLubyte colors[] = {255, 0, 0, 0, 255, 0, 0, 0, 255};
  fflEnableClientState(GL_VERTEX_ARRAY);
  fflEnableClientState(GL_COLOR_ARRAY);
  CHECK(fflIsEnabled(GL_VERTEX_ARRAY));
  CHECK_FALSE(fflIsEnabled(GL_NORMAL_ARRAY));
  fflVertexPointer(3, GL_FLOAT, 0, positions);
  fflColorPointer(3, GL_UNSIGNED_BYTE, 0, colors);
  fflDrawArrays(GL_TRIANGLES, 0, 3);
  const GLubyte order[] = {2, 1, 0};
  fflDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, order);
  CHECK(fflCapturedVertexCount() == 6);
  CHECK(ffl::current_capture()->vertices[3].color == glm::vec4(0, 0, 1, 1));
  fflPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  fflDisableClientState(GL_VERTEX_ARRAY);
  fflPopClientAttrib();
  CHECK(fflIsEnabled(GL_VERTEX_ARRAY));
  CHECK(fflGetError() == GL_NO_ERROR);
  fflDestroyContext(context);
}

TEST_CASE("texture unit 0's coordinates go with each vertex: glTexCoord, the array, lists, GL_CURRENT_BIT", "[arrays]") {
  Rig r;
  GLfloat t[4];
  r.gl.TexCoord4f(0.5f, 0.25f, 0, 1);
  r.ctx.GetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
  CHECK(glm::vec4(t[0], t[1], t[2], t[3]) == glm::vec4(0.5f, 0.25f, 0, 1));
  // glPushAttrib(GL_CURRENT_BIT) keeps them; other groups do not.
  r.gl.PushAttrib(GL_CURRENT_BIT);
  r.gl.TexCoord4f(9, 9, 9, 9);
  r.gl.PopAttrib();
  r.ctx.GetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
  CHECK(t[0] == 0.5f);
  r.gl.PushAttrib(GL_LIGHTING_BIT);
  r.gl.TexCoord4f(2, 3, 0, 1);
  r.gl.PopAttrib();
  r.ctx.GetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
  CHECK(t[0] == 2.0f);

  // Immediate mode: each vertex takes the coordinates current at its glVertex.
  r.gl.Begin(GL_TRIANGLES);
  for (int i = 0; i < 3; ++i) {
    r.gl.TexCoord4f(float(i), 1, 0, 1);
    r.gl.Vertex4f(float(i), 0, 0, 1);
  }
  r.gl.End();
  REQUIRE(r.capture.vertices.size() == 3);
  for (int i = 0; i < 3; ++i) CHECK(r.capture.vertices[i].texcoord == glm::vec4(float(i), 1, 0, 1));

  // The array, two components of shorts; after glDrawArrays the current coordinates are the
  // ones from before the draw, as for normals and colours.
  r.capture = {};
  const GLfloat positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::int16_t coordinates[] = {0, 0, 4, 0, 0, 4};
  r.va().EnableClientState(r.gl, GL_VERTEX_ARRAY, true);
  r.va().EnableClientState(r.gl, GL_TEXTURE_COORD_ARRAY, true);
  CHECK(r.va().IsEnabled(GL_TEXTURE_COORD_ARRAY));
  r.va().VertexPointer(r.gl, 3, GL_FLOAT, 0, positions);
  r.va().TexCoordPointer(r.gl, 2, GL_SHORT, 0, coordinates);
  REQUIRE(r.va().DrawArrays(r.gl, GL_TRIANGLES, 0, 3).empty());
  REQUIRE(r.capture.vertices.size() == 3);
  CHECK(r.capture.vertices[1].texcoord == glm::vec4(4, 0, 0, 1));
  CHECK(r.capture.vertices[2].texcoord == glm::vec4(0, 4, 0, 1));
  CHECK(r.capture.vertices[1].element == Context::kNoElement);  // glDrawArrays names no elements
  r.ctx.GetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
  CHECK(t[0] == 2.0f);
  r.va().TexCoordPointer(r.gl, 5, GL_FLOAT, 0, coordinates);
  CHECK(r.gl.GetError() == GL_INVALID_VALUE);
  r.va().TexCoordPointer(r.gl, 2, GL_UNSIGNED_BYTE, 0, coordinates);
  CHECK(r.gl.GetError() == GL_INVALID_ENUM);

  // Compiled into a list with the array's values, replayed when called.
  r.capture = {};
  const GLuint list = r.gl.GenLists(1);
  r.gl.NewList(list, GL_COMPILE);
  REQUIRE(r.va().DrawArrays(r.gl, GL_TRIANGLES, 0, 3).empty());
  r.gl.EndList();
  r.va().EnableClientState(r.gl, GL_TEXTURE_COORD_ARRAY, false);
  CHECK(r.capture.vertices.empty());
  r.gl.CallList(list);
  REQUIRE(r.capture.vertices.size() == 3);
  CHECK(r.capture.vertices[2].texcoord == glm::vec4(0, 4, 0, 1));

  // Interleaved T2F_N3F_V3F enables the coordinates at the front of each element.
  r.capture = {};
  const GLfloat interleaved[] = {0.5f, 0.75f, 0, 0, 1, 7, 8, 9};
  r.va().InterleavedArrays(r.gl, GL_T2F_N3F_V3F, 0, interleaved);
  REQUIRE(r.va().DrawArrays(r.gl, GL_POINTS, 0, 1).empty());
  REQUIRE(r.capture.vertices.size() == 1);
  CHECK(r.capture.vertices[0].texcoord == glm::vec4(0.5f, 0.75f, 0, 1));
  CHECK(r.capture.vertices[0].position == glm::vec4(7, 8, 9, 1));
}

TEST_CASE("glDrawElements's vertices name their element, in lists too", "[arrays]") {
  Rig r;
  const GLfloat positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const GLushort indices[] = {0, 1, 2, 2, 1, 3};
  r.va().EnableClientState(r.gl, GL_VERTEX_ARRAY, true);
  r.va().VertexPointer(r.gl, 3, GL_FLOAT, 0, positions);
  const GLuint list = r.gl.GenLists(1);
  r.gl.NewList(list, GL_COMPILE);
  REQUIRE(r.va().DrawElements(r.gl, GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, indices).empty());
  r.gl.EndList();
  for (int pass = 0; pass < 2; ++pass) {
    r.capture = {};
    if (pass == 0) REQUIRE(r.va().DrawElements(r.gl, GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, indices).empty());
    else r.gl.CallList(list);
    REQUIRE(r.capture.vertices.size() == 6);
    for (int i = 0; i < 6; ++i) {
      CHECK(r.capture.vertices[i].element == indices[i]);
      CHECK(r.capture.vertices[i].position == glm::vec4(positions[3 * indices[i]], positions[3 * indices[i] + 1], 0, 1));
    }
  }
  // A glVertex after the draw names none.
  r.capture = {};
  r.gl.Begin(GL_POINTS);
  r.gl.Vertex4f(0, 0, 0, 1);
  r.gl.End();
  REQUIRE(r.capture.vertices.size() == 1);
  CHECK(r.capture.vertices[0].element == Context::kNoElement);
}
