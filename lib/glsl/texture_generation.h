// GLSL stage (internal): texture coordinate generation in GLSL 1.20, for the generated programs
// (generator.cpp) and the CPU path's pass-through (pass_through.cpp), where a vertex shader
// replaces GL's fixed vertex stage and with it glTexGen.
#pragma once

#include <string>
#include <vector>

#include "ffl/glsl.h"

namespace ffl {

bool generates_any(const UnitTexGen& g);
bool generation_reads_eye(const UnitTexGen& g);     // eye linear, sphere and reflection maps
bool generation_reads_normal(const UnitTexGen& g);  // sphere, reflection and normal maps

// Statements that declare vec4 `name` as `coordinate` with unit `unit`'s generated components in
// place, as GL 2.1 section 2.11.4 forms them: `object` is the vec4 object position, `eye` the
// vec4 eye position and `normal` the vec3 eye normal (transformed, rescaled and normalised as
// lighting takes it); only those the modes read are named.
std::vector<std::string> generated_coordinate(int unit, const UnitTexGen& g, const std::string& name, const std::string& coordinate,
                                              const std::string& object, const std::string& eye, const std::string& normal);

}  // namespace ffl
