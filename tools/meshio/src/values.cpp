// tools/meshio/src/values.cpp — checked conversion of text tokens to mesh values.
#include "values.hpp"

#include <cmath>
#include <limits>

#include "text.hpp"

namespace rayproof::meshio::detail {

double float_max() noexcept { return static_cast<double>(std::numeric_limits<float>::max()); }

double coordinate_value(std::string_view token, float& as_float, const std::string& file, std::uint64_t line,
                        const std::string& what)
{
    if (!is_decimal_token(token)) {
        if (is_nonfinite_spelling(token))
            throw MeshError::at_line(file, line, "non-finite " + what + ": " + quote(token));
        throw MeshError::at_line(file, line, "expected a number for the " + what + ", found " + quote(token));
    }
    const double d = decimal_to_double(token);
    if (!std::isfinite(d)) throw MeshError::at_line(file, line, "the " + what + " " + quote(token) + " overflows double");
    as_float = decimal_to_float(token);
    if (!std::isfinite(as_float))
        throw MeshError::at_line(file, line,
                                 "the " + what + " " + quote(token) +
                                     " is outside the float range (OpenMesh reads coordinates as float)");
    return d;
}

Vec3<double> vertex_value(const std::string_view* tokens, std::array<float, 3>& as_float, const std::string& file,
                          std::uint64_t line, std::uint64_t vertex_number)
{
    static const char* const axis[3] = {"x", "y", "z"};
    Vec3<double> v;
    for (int k = 0; k < 3; ++k)
        v[k] = coordinate_value(tokens[k], as_float[static_cast<std::size_t>(k)], file, line,
                                std::string(axis[k]) + " coordinate of vertex " + std::to_string(vertex_number));
    return v;
}

double real_value(std::string_view token, const std::string& file, std::uint64_t line, const std::string& what)
{
    if (!is_decimal_token(token)) {
        if (is_nonfinite_spelling(token)) throw MeshError::at_line(file, line, "non-finite " + what + ": " + quote(token));
        throw MeshError::at_line(file, line, "expected a number for the " + what + ", found " + quote(token));
    }
    const double d = decimal_to_double(token);
    if (!std::isfinite(d)) throw MeshError::at_line(file, line, "the " + what + " " + quote(token) + " overflows double");
    return d;
}

std::uint64_t count_value(std::string_view token, std::uint64_t max, const std::string& file, std::uint64_t line,
                          const std::string& what)
{
    if (!is_integer_token(token))
        throw MeshError::at_line(file, line, "expected an integer " + what + ", found " + quote(token));
    if (is_negative_integer(token)) throw MeshError::at_line(file, line, "negative " + what + " " + quote(token));
    const auto v = integer_value(token, 0, static_cast<std::int64_t>(max));
    if (!v) throw MeshError::at_line(file, line, "the " + what + " " + quote(token) + " exceeds " + std::to_string(max));
    return static_cast<std::uint64_t>(*v);
}

} // namespace rayproof::meshio::detail
