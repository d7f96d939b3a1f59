// The argument syntax the commands share (docs/commands.md): comma-separated number lists, sizes
// WxH, directions THETA,PHI and light specs dir:AZ,EL[,I] | point:X,Y,Z[,I].
#pragma once
#include <string>
#include <vector>

#include "btf/directions.hpp"
#include "render/renderer.hpp"

namespace vkbtf::app {

// Comma-separated finite numbers into `out`; false when any item is not one.
bool parse_number_list(const std::string& text, std::vector<double>& out);
// The numbers of a list already checked by parse_number_list (an unparsable one gives what parsed).
[[nodiscard]] std::vector<double> numbers_of(const std::string& text);

// "WxH" as two integers (sscanf's reading: "64x32"); false when the text is anything else.
bool parse_size(const std::string& text, int& width, int& height);

// "THETA,PHI" in degrees; vkbtf::Error "--WHAT 'TEXT': expected THETA,PHI in degrees" otherwise.
[[nodiscard]] Direction parse_direction(const std::string& text, const char* what);

// A light of `vkbtf render` (syntax checked before: dir:AZ,EL[,I] or point:X,Y,Z[,I]).
[[nodiscard]] render::Light light_from_spec(const std::string& spec);

// Empty when the value parses, else the problem (the validators of `vkbtf render`'s arguments).
[[nodiscard]] std::string check_render_size(const std::string& value);
[[nodiscard]] std::string check_render_numbers(const std::string& value, int min_count, int max_count);
[[nodiscard]] std::string check_render_light(const std::string& value);
[[nodiscard]] std::string check_render_camera(const std::string& value);
[[nodiscard]] std::string check_render_background(const std::string& value);

}  // namespace vkbtf::app
