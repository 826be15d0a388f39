// tools/meshio/src/ply_reader.cpp — the PLY validator (ASCII, binary little and big endian).
//
// Header: "ply", "format ascii|binary_little_endian|binary_big_endian 1.0", then comment,
// obj_info, element, property and blank lines, then "end_header". Types: char uchar short ushort
// int uint float double and int8 uint8 int16 uint16 int32 uint32 float32 float64.
// Elements: "vertex" (required, scalar x, y, z of a real type) and "face" (optional; its first
// property the list vertex_indices or vertex_index) once each; any other element with scalar
// properties only, skipped. ASCII bodies: one element instance per line, every token of its
// declared type and range. Binary bodies: exactly as long as the header says, no trailing bytes.
// Faces have >= 3 indices in range; coordinates are finite and within float range.
//
// OpenMesh 9's PLY reader reads only a subset correctly; outside it, it silently misreads (it
// skips list properties of other elements as if they were scalars, drops the properties before
// vertex_indices, skips any other list of 'face' (texcoord too) as if it were a scalar, reads
// integer-typed normals and double-typed colours with the wrong size, rejects list counts other
// than uchar/uint8/uint16/int) — such headers are rejected here
// with the reason. The file is given to OpenMesh unchanged (plus a final newline for ASCII).
// Lists are therefore allowed only as the face's vertex_indices; other elements and properties
// (normals, colours, materials, edges, ...) are checked and ignored.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "parsed_mesh.hpp"
#include "text.hpp"
#include "values.hpp"

namespace rayproof::meshio::detail {

namespace {

struct PlyType {
    const char* name;
    int size;
    bool is_int, is_signed, is_double;
    std::int64_t lo, hi;
};

const PlyType ply_types[] = {
    {"char", 1, true, true, false, -128, 127},
    {"int8", 1, true, true, false, -128, 127},
    {"uchar", 1, true, false, false, 0, 255},
    {"uint8", 1, true, false, false, 0, 255},
    {"short", 2, true, true, false, -32768, 32767},
    {"int16", 2, true, true, false, -32768, 32767},
    {"ushort", 2, true, false, false, 0, 65535},
    {"uint16", 2, true, false, false, 0, 65535},
    {"int", 4, true, true, false, -2147483648LL, 2147483647LL},
    {"int32", 4, true, true, false, -2147483648LL, 2147483647LL},
    {"uint", 4, true, false, false, 0, 4294967295LL},
    {"uint32", 4, true, false, false, 0, 4294967295LL},
    {"float", 4, false, true, false, 0, 0},
    {"float32", 4, false, true, false, 0, 0},
    {"double", 8, false, true, true, 0, 0},
    {"float64", 8, false, true, true, 0, 0},
};

const PlyType* find_type(std::string_view name)
{
    for (const PlyType& t : ply_types)
        if (name == t.name) return &t;
    return nullptr;
}

// List count types OpenMesh 9 accepts (checked against libOpenMeshCore 9.0).
bool openmesh_count_type(std::string_view name)
{
    return name == "uchar" || name == "uint8" || name == "uint16" || name == "int";
}

enum class Role { other, x, y, z, indices, real_attribute, colour, texnumber };

struct Property {
    std::string name;
    const PlyType* type = nullptr;       // scalar type, or list entry type
    const PlyType* count_type = nullptr; // lists only
    Role role = Role::other;
    std::uint64_t line = 0;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> props;
    std::uint64_t line = 0;
};

enum class Encoding { ascii, little, big };

class PlyParser {
public:
    PlyParser(std::string_view content, const std::string& name) : s_(content), name_(name) {}

    ParsedMesh run()
    {
        header();
        out_.openmesh_extension = ".ply";
        out_.face_filter = OpenMeshFaceFilter::none;
        const Element* vertex = nullptr;
        for (const Element& e : elements_)
            if (e.name == "vertex") vertex = &e;
        nv_ = vertex->count;
        const std::size_t body = s_.size() - body_offset_;
        out_.vertices.reserve(plausible_count(nv_, body, 3));
        out_.vertices_f.reserve(plausible_count(nv_, body, 3));
        out_.vertex_where.reserve(plausible_count(nv_, body, 3));
        if (encoding_ == Encoding::ascii) ascii_body();
        else binary_body();
        out_.openmesh_input.assign(s_.data(), s_.size());
        if (encoding_ == Encoding::ascii && !s_.empty() && s_.back() != '\n') out_.openmesh_input += '\n';
        return std::move(out_);
    }

private:
    [[noreturn]] void fail_line(std::uint64_t line, const std::string& m) const { throw MeshError::at_line(name_, line, m); }
    [[noreturn]] void fail_byte(std::uint64_t off, const std::string& m) const { throw MeshError::at_byte(name_, off, m); }

    // Header and ASCII body lines are plain text (see text.hpp's reject_control_characters).
    void plain(const Line& line) const
    {
        for (std::size_t i = 0; i < line.text.size(); ++i) {
            const auto c = static_cast<unsigned char>(line.text[i]);
            if (c >= 0x20 || c == '\t' || c == '\r') continue;
            const std::size_t at = line.offset + i;
            if (c == 0) fail_line(line.number, "NUL byte at byte " + std::to_string(at) + " in the text of a PLY file");
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02x", c);
            fail_line(line.number, std::string("control character ") + hex + " at byte " + std::to_string(at) +
                                       " (text may contain tab, LF and CR only)");
        }
    }

    // Where OpenMesh's header parser stands after a line: after its last token, or, for a
    // comment (read with getline), at the start of the next line.
    std::size_t token_end(std::string_view token) const { return static_cast<std::size_t>(token.data() + token.size() - s_.data()); }

    // ---- header -----------------------------------------------------------------------------
    void header()
    {
        Line line;
        std::vector<std::string_view> tok;
        if (!lines_.next(line)) fail_line(1, "unexpected end of file: no PLY header");
        plain(line);
        split_tokens(line.text, tok);
        if (!(tok.size() == 1 && (tok[0] == "ply" || tok[0] == "PLY")))
            fail_line(line.number, "expected the PLY magic line 'ply', found " + quote(line.text));
        if (!lines_.next(line)) fail_line(lines_.eof_line(), "unexpected end of file: expected the format line");
        plain(line);
        split_tokens(line.text, tok);
        if (tok.empty() || tok[0] != "format")
            fail_line(line.number, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0' as the second "
                                   "line, found " + quote(line.text));
        if (tok.size() != 3) fail_line(line.number, "the format line needs 2 values, found " + std::to_string(tok.size() - 1));
        if (tok[1] == "ascii") encoding_ = Encoding::ascii;
        else if (tok[1] == "binary_little_endian") encoding_ = Encoding::little;
        else if (tok[1] == "binary_big_endian") encoding_ = Encoding::big;
        else fail_line(line.number, "unknown PLY format " + quote(tok[1]));
        if (tok[2] != "1.0") fail_line(line.number, "unsupported PLY version " + quote(tok[2]) + " (only 1.0)");
        std::size_t om_pos = token_end(tok.back());

        for (;;) {
            if (!lines_.next(line)) fail_line(lines_.eof_line(), "unexpected end of file: the header has no end_header");
            plain(line);
            split_tokens(line.text, tok);
            if (tok.empty()) continue;
            const std::string_view k = tok[0];
            if (k != "end_header") om_pos = k == "comment" ? lines_.offset() : token_end(tok.back());
            if (k == "comment") continue;
            if (k == "obj_info") {
                // OpenMesh's header parser reads obj_info's words as keywords.
                for (std::size_t i = 1; i < tok.size(); ++i)
                    if (tok[i] == "element" || tok[i] == "property" || tok[i] == "end_header" || tok[i] == "comment" ||
                        tok[i] == "format")
                        fail_line(line.number, "obj_info containing the keyword " + quote(tok[i]) +
                                                   " (OpenMesh's reader would take it for a header line)");
                continue;
            }
            if (k == "element") element_line(line, tok);
            else if (k == "property") property_line(line, tok);
            else if (k == "end_header") {
                if (tok.size() != 1) fail_line(line.number, "extra values after end_header");
                end_header_line_ = line.number;
                break;
            } else fail_line(line.number, "unknown PLY header keyword " + quote(k));
        }
        body_offset_ = lines_.offset();
        if (encoding_ != Encoding::ascii) {
            // The binary body starts right after "end_header\n" (or "\r\n"): nothing else on it.
            const std::size_t eol = body_offset_ - 1; // the '\n'
            if (body_offset_ == 0 || s_[eol] != '\n')
                fail_line(end_header_line_, "unexpected end of file after end_header (no newline)");
            std::size_t start = eol;
            while (start > 0 && s_[start - 1] != '\n') --start;
            std::string_view l = s_.substr(start, eol - start);
            if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
            if (l != "end_header")
                fail_line(end_header_line_, "in a binary PLY, end_header must be alone on its line, without spaces");
            // OpenMesh does not look for the end of the end_header line: it seeks 12 bytes (14
            // after a CR LF) past where its parser stood before reading "end_header".
            const bool crlf = om_pos + 1 < s_.size() && s_[om_pos] == '\r' && s_[om_pos + 1] == '\n';
            const std::size_t om_start = om_pos + (crlf ? 14 : 12);
            if (om_start != body_offset_)
                fail_line(end_header_line_, "OpenMesh's reader would start the binary data at byte " +
                                                std::to_string(om_start) + ", not " + std::to_string(body_offset_) +
                                                ": the line before end_header must end right after its last word "
                                                "(no comment, blank line or trailing space there)");
        }
        finish_header();
    }

    void element_line(const Line& line, const std::vector<std::string_view>& tok)
    {
        if (tok.size() != 3) fail_line(line.number, "'element' needs a name and a count");
        for (const Element& e : elements_)
            if (e.name == tok[1]) fail_line(line.number, "duplicate element " + quote(tok[1]));
        if (find_type(tok[1])) fail_line(line.number, "element named like a type: " + quote(tok[1]));
        Element e;
        e.name = std::string(tok[1]);
        e.count = count_value(tok[2], 0xFFFFFFFFu, name_, line.number, "count of element " + quote(tok[1]));
        e.line = line.number;
        elements_.push_back(std::move(e));
    }

    void property_line(const Line& line, const std::vector<std::string_view>& tok)
    {
        if (elements_.empty()) fail_line(line.number, "property before any element");
        Element& e = elements_.back();
        Property p;
        p.line = line.number;
        if (tok.size() >= 2 && tok[1] == "list") {
            if (tok.size() != 5) fail_line(line.number, "'property list' needs a count type, an entry type and a name");
            p.count_type = find_type(tok[2]);
            p.type = find_type(tok[3]);
            if (!p.count_type) fail_line(line.number, "unknown type " + quote(tok[2]));
            if (!p.type) fail_line(line.number, "unknown type " + quote(tok[3]));
            if (!p.count_type->is_int) fail_line(line.number, "list count type " + quote(tok[2]) + " is not an integer type");
            p.name = std::string(tok[4]);
        } else {
            if (tok.size() != 3) fail_line(line.number, "'property' needs a type and a name");
            p.type = find_type(tok[1]);
            if (!p.type) fail_line(line.number, "unknown type " + quote(tok[1]));
            p.name = std::string(tok[2]);
        }
        if (find_type(p.name)) fail_line(line.number, "property named like a type: " + quote(p.name));
        for (const Property& q : e.props)
            if (q.name == p.name) fail_line(line.number, "duplicate property " + quote(p.name) + " in element " + quote(e.name));
        e.props.push_back(std::move(p));
    }

    // Roles and OpenMesh's restrictions, once the header is complete.
    void finish_header()
    {
        bool have_vertex = false;
        for (Element& e : elements_) {
            const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
            have_vertex = have_vertex || is_vertex;
            for (std::size_t i = 0; i < e.props.size(); ++i) {
                Property& p = e.props[i];
                const std::string what = "property " + quote(p.name) + " of element " + quote(e.name);
                const bool real = !p.type->is_int;
                if (is_vertex) {
                    if (p.count_type)
                        fail_line(p.line, "list " + what + ": OpenMesh's reader can skip lists only in 'face'");
                    if (p.name == "x" || p.name == "y" || p.name == "z") {
                        if (!real) fail_line(p.line, what + " must be float or double (OpenMesh misreads integer coordinates)");
                        p.role = p.name == "x" ? Role::x : (p.name == "y" ? Role::y : Role::z);
                    } else if (p.name == "nx" || p.name == "ny" || p.name == "nz" || p.name == "u" || p.name == "v" ||
                               p.name == "s" || p.name == "t") {
                        if (!real) fail_line(p.line, what + " must be float or double (OpenMesh reads it as a real)");
                        p.role = Role::real_attribute;
                    } else if (p.name == "red" || p.name == "green" || p.name == "blue" || p.name == "alpha" ||
                               p.name == "diffuse_red" || p.name == "diffuse_green" || p.name == "diffuse_blue") {
                        if (p.type->is_double)
                            fail_line(p.line, what + " must be an integer type or float (OpenMesh misreads double colours)");
                        p.role = Role::colour;
                    }
                } else if (is_face) {
                    if (i == 0) {
                        if (!(p.count_type && (p.name == "vertex_indices" || p.name == "vertex_index")))
                            fail_line(p.line, "the first property of 'face' must be the list vertex_indices (OpenMesh's "
                                              "reader drops the properties before it), found " + quote(p.name));
                        if (!openmesh_count_type(p.count_type->name))
                            fail_line(p.line, "list count type " + quote(p.count_type->name) +
                                                  " is not supported by OpenMesh's reader (uchar, uint8, uint16, int)");
                        if (!p.type->is_int) fail_line(p.line, "vertex indices must have an integer type, not " + quote(p.type->name));
                        p.role = Role::indices;
                    } else if (p.count_type) {
                        // OpenMesh 9.0 skips any other list (texcoord included) as if it were one
                        // scalar: checked against libOpenMeshCore 9.0.
                        fail_line(p.line, "list " + what + ": OpenMesh's reader can read no list in 'face' but vertex_indices");
                    } else if (p.name == "red" || p.name == "green" || p.name == "blue" || p.name == "alpha") {
                        if (p.type->is_double)
                            fail_line(p.line, what + " must be an integer type or float (OpenMesh misreads double colours)");
                        p.role = Role::colour;
                    } else if (p.name == "texnumber") {
                        if (real) fail_line(p.line, what + " must have an integer type");
                        p.role = Role::texnumber;
                    } else if (p.name == "vertex_indices" || p.name == "vertex_index") {
                        fail_line(p.line, "second vertex index list " + quote(p.name));
                    }
                } else if (p.count_type) {
                    fail_line(p.line, "list " + what + ": OpenMesh's reader can skip lists only in 'face'");
                }
            }
            if (is_vertex) {
                for (const char* axis : {"x", "y", "z"}) {
                    bool found = false;
                    for (const Property& p : e.props) found = found || p.name == axis;
                    if (!found) fail_line(e.line, std::string("element 'vertex' has no '") + axis + "' property");
                }
            }
            if (is_face && e.props.empty()) fail_line(e.line, "element 'face' has no vertex_indices property");
            // No data, but OpenMesh (and a reader) would still loop over its count.
            if (e.props.empty() && e.count > 0)
                fail_line(e.line, "element " + quote(e.name) + " has a count but no properties");
        }
        if (!have_vertex) fail_line(end_header_line_, "the header declares no 'vertex' element");
    }

    // ---- ASCII body ---------------------------------------------------------------------------
    void ascii_body()
    {
        Line line;
        std::vector<std::string_view> tok;
        for (const Element& e : elements_) {
            const bool is_vertex = e.name == "vertex";
            for (std::uint64_t i = 0; i < e.count; ++i) {
                do {
                    if (!lines_.next(line))
                        fail_line(lines_.eof_line(), "unexpected end of file: " + std::to_string(i) + " of " +
                                                         std::to_string(e.count) + " '" + e.name + "' elements read");
                    split_tokens(line.text, tok);
                    plain(line);
                } while (tok.empty());
                const std::string item = e.name + " " + std::to_string(i);
                std::size_t t = 0;
                Vec3<double> v{};
                std::array<float, 3> vf{};
                auto next = [&](const Property& p) -> std::string_view {
                    if (t >= tok.size())
                        fail_line(line.number, item + " ends before its property " + quote(p.name) + " (" +
                                                   std::to_string(tok.size()) + " values on the line)");
                    return tok[t++];
                };
                for (const Property& p : e.props) {
                    if (p.count_type) {
                        const std::string_view ct = next(p);
                        const std::int64_t n = ascii_integer(ct, *p.count_type, line.number, "count of list " + quote(p.name) + " of " + item);
                        if (n < 0) fail_line(line.number, "negative count " + quote(ct) + " of list " + quote(p.name) + " of " + item);
                        if (p.role == Role::indices && n < 3)
                            fail_line(line.number, item + " has " + std::to_string(n) + " vertices, at least 3 needed");
                        if (static_cast<std::uint64_t>(n) > tok.size() - t)
                            fail_line(line.number, item + " lists " + std::to_string(tok.size() - t) + " of the " +
                                                       std::to_string(n) + " values of its list " + quote(p.name));
                        for (std::int64_t k = 0; k < n; ++k) {
                            const std::string_view et = next(p);
                            if (p.role == Role::indices) {
                                const std::int64_t idx = ascii_integer(et, *p.type, line.number, "vertex index of " + item);
                                if (idx < 0 || static_cast<std::uint64_t>(idx) >= nv_)
                                    fail_line(line.number, "vertex index " + quote(et) + " of " + item + " is out of range (" +
                                                               std::to_string(nv_) + " vertices)");
                                out_.face_indices.push_back(static_cast<std::uint32_t>(idx));
                            } else {
                                ascii_scalar(et, *p.type, line.number, "entry of list " + quote(p.name) + " of " + item);
                            }
                        }
                        if (p.role == Role::indices) out_.end_face({true, line.number});
                    } else {
                        const std::string_view st = next(p);
                        if (p.role == Role::x || p.role == Role::y || p.role == Role::z) {
                            const int axis = p.role == Role::x ? 0 : (p.role == Role::y ? 1 : 2);
                            v[axis] = coordinate_value(st, vf[static_cast<std::size_t>(axis)], name_, line.number,
                                                       p.name + " coordinate of vertex " + std::to_string(i));
                        } else {
                            const std::string what = "property " + quote(p.name) + " of " + item;
                            ascii_scalar(st, *p.type, line.number, what);
                            // OpenMesh's ASCII reader parses these into float and int whatever their type.
                            if (p.role == Role::real_attribute && !std::isfinite(decimal_to_float(st)))
                                fail_line(line.number, "the " + what + " " + quote(st) +
                                                           " is outside the float range (OpenMesh reads it as float)");
                            if (p.role == Role::colour && p.type->is_int && !integer_value(st, -2147483648LL, 2147483647LL))
                                fail_line(line.number, "the " + what + " " + quote(st) +
                                                           " is outside the int range (OpenMesh reads it as int)");
                        }
                    }
                }
                if (t != tok.size())
                    fail_line(line.number, item + " has " + std::to_string(tok.size() - t) + " extra value" +
                                               (tok.size() - t == 1 ? "" : "s") + " " + quote(tok[t]) + "...");
                if (is_vertex) out_.add_vertex(v, vf, {true, line.number});
            }
        }
        while (lines_.next(line)) {
            plain(line);
            split_tokens(line.text, tok);
            if (!tok.empty())
                fail_line(line.number, "trailing content " + quote(tok[0]) + " after the last element");
        }
    }

    std::int64_t ascii_integer(std::string_view t, const PlyType& type, std::uint64_t line, const std::string& what)
    {
        if (!is_integer_token(t)) fail_line(line, "expected an integer (" + std::string(type.name) + ") for the " + what + ", found " + quote(t));
        const auto v = integer_value(t, type.lo, type.hi);
        if (!v) fail_line(line, "the " + what + " " + quote(t) + " is out of the range of " + type.name);
        return *v;
    }

    void ascii_scalar(std::string_view t, const PlyType& type, std::uint64_t line, const std::string& what)
    {
        if (type.is_int) {
            ascii_integer(t, type, line, what);
            return;
        }
        const double d = real_value(t, name_, line, what);
        if (!type.is_double && !std::isfinite(decimal_to_float(t)))
            fail_line(line, "the " + what + " " + quote(t) + " is outside the float range of its type");
        (void)d;
    }

    // ---- binary body --------------------------------------------------------------------------
    const unsigned char* bytes(std::size_t off) const { return reinterpret_cast<const unsigned char*>(s_.data()) + off; }

    void need(std::size_t n, const std::string& what) const
    {
        if (s_.size() - pos_ < n)
            fail_byte(s_.size(), "unexpected end of file: " + what + " needs " + std::to_string(n) + " byte" +
                                     (n == 1 ? "" : "s") + " at byte " + std::to_string(pos_) + ", " +
                                     std::to_string(s_.size() - pos_) + " left");
    }

    std::uint64_t raw(int size)
    {
        std::uint64_t v = 0;
        const unsigned char* b = bytes(pos_);
        for (int k = 0; k < size; ++k) {
            const int shift = encoding_ == Encoding::little ? 8 * k : 8 * (size - 1 - k);
            v |= std::uint64_t{b[k]} << shift;
        }
        pos_ += static_cast<std::size_t>(size);
        return v;
    }

    std::int64_t binary_integer(const PlyType& type, const std::string& what)
    {
        need(static_cast<std::size_t>(type.size), what);
        const std::uint64_t r = raw(type.size);
        if (!type.is_signed) return static_cast<std::int64_t>(r);
        const int bits = 8 * type.size;
        const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
        return static_cast<std::int64_t>(r ^ sign) - static_cast<std::int64_t>(sign);
    }

    double binary_real(const PlyType& type, const std::string& what, float* as_float = nullptr)
    {
        need(static_cast<std::size_t>(type.size), what);
        const std::uint64_t r = raw(type.size);
        if (type.size == 4) {
            const auto u = static_cast<std::uint32_t>(r);
            float f;
            std::memcpy(&f, &u, 4);
            if (as_float) *as_float = f;
            return static_cast<double>(f);
        }
        double d;
        std::memcpy(&d, &r, 8);
        if (as_float && std::isfinite(d) && std::fabs(d) <= float_max()) *as_float = static_cast<float>(d);
        return d;
    }

    void binary_body()
    {
        pos_ = body_offset_;
        for (const Element& e : elements_) {
            const bool is_vertex = e.name == "vertex";
            for (std::uint64_t i = 0; i < e.count; ++i) {
                const std::size_t start = pos_;
                Vec3<double> v{};
                std::array<float, 3> vf{};
                for (const Property& p : e.props) {
                    const std::string what = "property " + quote(p.name) + " of " + e.name + " " + std::to_string(i);
                    if (p.count_type) {
                        const std::size_t at = pos_;
                        const std::int64_t n = binary_integer(*p.count_type, "the count of " + what);
                        if (n < 0) fail_byte(at, "negative count " + std::to_string(n) + " of the list " + what);
                        if (p.role == Role::indices && n < 3)
                            fail_byte(at, "face " + std::to_string(i) + " has " + std::to_string(n) + " vertices, at least 3 needed");
                        need(static_cast<std::size_t>(n) * static_cast<std::size_t>(p.type->size), "the list " + what);
                        for (std::int64_t k = 0; k < n; ++k) {
                            const std::size_t eat = pos_;
                            if (p.role == Role::indices) {
                                const std::int64_t idx = binary_integer(*p.type, what);
                                if (idx < 0 || static_cast<std::uint64_t>(idx) >= nv_)
                                    fail_byte(eat, "vertex index " + std::to_string(idx) + " of face " + std::to_string(i) +
                                                       " is out of range (" + std::to_string(nv_) + " vertices)");
                                out_.face_indices.push_back(static_cast<std::uint32_t>(idx));
                            } else {
                                pos_ += static_cast<std::size_t>(p.type->size);
                            }
                        }
                        if (p.role == Role::indices) out_.end_face({false, start});
                    } else if (p.role == Role::x || p.role == Role::y || p.role == Role::z) {
                        const int axis = p.role == Role::x ? 0 : (p.role == Role::y ? 1 : 2);
                        const std::size_t at = pos_;
                        const double d = binary_real(*p.type, what, &vf[static_cast<std::size_t>(axis)]);
                        const std::string coord = p.name + " coordinate of vertex " + std::to_string(i);
                        if (!std::isfinite(d)) fail_byte(at, "non-finite " + coord);
                        if (std::fabs(d) > float_max())
                            fail_byte(at, "the " + coord + " is outside the float range (OpenMesh reads coordinates as float)");
                        v[axis] = d;
                    } else {
                        need(static_cast<std::size_t>(p.type->size), what);
                        pos_ += static_cast<std::size_t>(p.type->size);
                    }
                }
                if (is_vertex) out_.add_vertex(v, vf, {false, start});
            }
        }
        if (pos_ != s_.size())
            fail_byte(pos_, std::to_string(s_.size() - pos_) + " trailing byte" + (s_.size() - pos_ == 1 ? "" : "s") +
                                " after the last element");
    }

    std::string_view s_;
    const std::string& name_;
    LineReader lines_{s_};
    Encoding encoding_ = Encoding::ascii;
    std::vector<Element> elements_;
    std::uint64_t end_header_line_ = 0;
    std::size_t body_offset_ = 0, pos_ = 0;
    std::uint64_t nv_ = 0;
    ParsedMesh out_;
};

} // namespace

ParsedMesh parse_ply(std::string_view content, const std::string& name) { return PlyParser(content, name).run(); }

} // namespace rayproof::meshio::detail
