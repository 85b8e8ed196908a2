// GLSL stage (internal): texture coordinate generation in GLSL 1.20, for the generated programs
// (generator.cpp) and the CPU path's pass-through (pass_through.cpp), where a vertex shader
// replaces GL's fixed vertex stage and with it glTexGen.
#pragma once

#include <string>
#include <vector>

#include "ffl/glsl.h"

namespace ffl {

bool generation_reads_eye(const UnitTexGen& g);     // eye linear, sphere and reflection maps
bool generation_reads_normal(const UnitTexGen& g);  // sphere, reflection and normal maps

// The coordinate unit `unit` gives GL's fixed fragment stage: `coordinate` itself where `g`
// generates none of it, else vec4 ffl_tc<unit>, which the statements appended to `statements`
// declare as `coordinate` with the generated components in place, as GL 2.1 section 2.11.4
// forms them. `object` is the vec4 object position, `eye` the vec4 eye position and `normal` the
// vec3 eye normal (transformed, rescaled and normalised as lighting takes it); only those the
// modes read are named.
std::string generated_coordinate(int unit, const UnitTexGen& g, const std::string& coordinate, const std::string& object,
                                 const std::string& eye, const std::string& normal, std::vector<std::string>& statements);

}  // namespace ffl
