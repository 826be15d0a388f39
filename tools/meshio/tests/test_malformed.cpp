// tools/meshio/tests/test_malformed.cpp — malformed files, table-driven: each must throw
// MeshError whose what() starts with exactly "<file>:<line>: " (text), "<file>:byte <n>: "
// (binary) or "<file>: " (no position) and names the defect; nothing is returned (the target
// mesh is left untouched), through the path API and the stream API alike.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "meshio_test_support.hpp"

using namespace meshio_test;
using rayproof::meshio::format_from_extension;
using rayproof::meshio::read_mesh;

namespace {

struct Case {
    std::string file;     // name of the file written (its extension picks the format)
    std::string content;  // its bytes
    std::string where;    // "3" (line), "byte 84" (offset) or "" (no position)
    std::string fragment; // part of the message
};

// ---- binary builders ----
std::string le32(std::uint32_t v)
{
    std::string s(4, '\0');
    for (int i = 0; i < 4; ++i) s[static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xff);
    return s;
}
std::string be32(std::uint32_t v)
{
    std::string s(4, '\0');
    for (int i = 0; i < 4; ++i) s[static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * (3 - i))) & 0xff);
    return s;
}
std::string f32(float f)
{
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    return le32(u);
}
std::string stl_record(const float (&v)[9])
{
    std::string r = f32(0) + f32(0) + f32(1);
    for (float x : v) r += f32(x);
    return r + std::string(2, '\0');
}
std::string stl_header(std::uint32_t n) { return std::string(80, ' ') + le32(n); }
const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};

// A binary little-endian PLY triangle: 3 float vertices, one face (uchar count, int indices).
const std::string ply_le_header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                                  "property float y\nproperty float z\nelement face 1\n"
                                  "property list uchar int vertex_indices\nend_header\n";
std::string ply_le_vertices()
{
    std::string b;
    for (float x : tri) b += f32(x);
    return b;
}
std::string ply_le_face(std::uint8_t n, std::vector<std::uint32_t> idx)
{
    std::string b(1, static_cast<char>(n));
    for (auto i : idx) b += le32(i);
    return b;
}

const std::string ply_be_int_header = "ply\nformat binary_big_endian 1.0\nelement vertex 0\nproperty float x\n"
                                      "property float y\nproperty float z\nelement face 1\n"
                                      "property list int int vertex_indices\nend_header\n";
const std::string tri_off_body = "0 0 0\n1 0 0\n0 1 0\n";
const std::string ply_ascii_header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                     "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
const std::string stl_facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";

std::vector<Case> cases()
{
    const std::string H = ply_le_header;
    const std::size_t h = H.size();
    return {
        // ---- OFF ----
        {"wrong_header.off", "OF\n3 1 0\n" + tri_off_body + "3 0 1 2\n", "1", "expected the OFF header ([ST][C][N]OFF), found 'OF'"},
        {"ply_named_off.off", ply_ascii_header, "1", "(the content looks like PLY)"},
        {"four_off.off", "4OFF\n1 0 0\n0 0 0 1\n", "1", "only 3-dimensional OFF"},
        {"binary_off.off", "OFF BINARY\n", "1", "binary OFF is not supported"},
        {"counts_on_header.off", "OFF 3 1 0\n" + tri_off_body + "3 0 1 2\n", "1", "must be alone on its line"},
        {"two_counts.off", "OFF\n3 1\n" + tri_off_body + "3 0 1 2\n", "2", "expected 3 counts 'vertices faces edges', found 2 values"},
        {"count_not_integer.off", "OFF\n3 x 0\n", "2", "expected an integer face count, found 'x'"},
        {"negative_count.off", "OFF\n-3 1 0\n", "2", "negative vertex count '-3'"},
        {"huge_count.off", "OFF\n99999999999 1 0\n", "2", "the vertex count '99999999999' exceeds 4294967295"},
        {"vertex_two_values.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "4", "vertex 1 has 2 values, expected 3 coordinates"},
        {"vertex_four_values.off", "# c\nOFF\n3 1 0\n0 0 0 1\n1 0 0\n0 1 0\n3 0 1 2\n", "4", "vertex 0 has 4 values; 'OFF' vertices have 3 coordinates"},
        {"vertex_not_a_number.off", "OFF\n3 1 0\n0 abc 0\n1 0 0\n0 1 0\n3 0 1 2\n", "3", "expected a number for the y coordinate of vertex 0, found 'abc'"},
        {"vertex_nan.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "3", "non-finite x coordinate of vertex 0: 'nan'"},
        {"vertex_inf.off", "OFF\n3 1 0\n0 0 0\n1 0 -inf\n0 1 0\n3 0 1 2\n", "4", "non-finite z coordinate of vertex 1: '-inf'"},
        {"vertex_overflow.off", "OFF\n3 1 0\n0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n", "4", "the x coordinate of vertex 1 '1e999' overflows double"},
        {"vertex_beyond_float.off", "OFF\n3 1 0\n0 0 0\n0 0 0\n0 1e39 0\n3 0 1 2\n", "5", "is outside the float range (OpenMesh reads coordinates as float)"},
        {"vertex_hex_float.off", "OFF\n3 1 0\n0x1p3 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "3", "expected a number for the x coordinate of vertex 0, found '0x1p3'"},
        {"coff_without_colour.off", "COFF\n3 1 0\n0 0 0\n1 0 0 1 1 1\n0 1 0 1 1 1\n3 0 1 2\n", "3", "'COFF' vertices have 3 coordinates, a colour of 1, 3 or 4 values"},
        {"noff_without_normal.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0\n0 1 0 0 0 1\n3 0 1 2\n", "4", "'NOFF' vertices have 3 coordinates, 3 normal components"},
        {"face_two_vertices.off", "OFF\n3 1 0\n" + tri_off_body + "2 0 1\n", "6", "face 0 has 2 vertices, at least 3 needed"},
        {"face_no_vertices.off", "OFF\n3 1 0\n" + tri_off_body + "0\n", "6", "face 0 has 0 vertices, at least 3 needed"},
        {"face_missing_index.off", "OFF\n3 2 0\n" + tri_off_body + "3 0 1 2\n4 0 1 2\n", "7", "face 1 lists 3 of its 4 vertex indices"},
        {"face_negative_index.off", "OFF\n3 1 0\n" + tri_off_body + "3 0 -1 2\n", "6", "negative vertex index '-1' in face 0"},
        {"face_index_out_of_range.off", "OFF\n3 1 0\n" + tri_off_body + "3 0 1 3\n", "6", "vertex index '3' in face 0 is out of range (3 vertices)"},
        {"face_index_not_integer.off", "OFF\n3 1 0\n" + tri_off_body + "3 0 1.5 2\n", "6", "expected an integer vertex index in face 0, found '1.5'"},
        {"face_two_colour_values.off", "OFF\n3 1 0\n" + tri_off_body + "3 0 1 2 0.5 0.5\n", "6", "face 0 has 2 values after its indices; a face colour has 1, 3 or 4"},
        {"face_colour_not_a_number.off", "OFF\n3 1 0\n" + tri_off_body + "3 0 1 2 red\n", "6", "expected a number for the colour value of face 0, found 'red'"},
        {"truncated_vertices.off", "OFF\n3 1 0\n0 0 0\n", "4", "unexpected end of file: 1 of 3 vertices read"},
        {"truncated_faces.off", "OFF\n3 2 0\n" + tri_off_body + "3 0 1 2", "6", "unexpected end of file: 1 of 2 faces read"},
        {"truncated_counts.off", "OFF\n", "2", "unexpected end of file: expected the counts line"},
        {"trailing_face.off", "OFF\n3 1 0\n" + tri_off_body + "3 0 1 2\n3 2 1 0\n", "7", "trailing content '3' after the last face (the header declares 1 face)"},
        {"only_comments.off", "# nothing\n\n", "3", "unexpected end of file: no OFF header"},
        {"nul_byte.off", std::string("OFF\n3 1 0\n0 0\0 0\n", 17), "3", "NUL byte at byte 13: this is not a text file"},
        // ---- OBJ ----
        {"unknown_statement.obj", "v 0 0 0\nxyz 1\n", "2", "unknown OBJ statement 'xyz'"},
        {"vertex_two_values.obj", "v 1 2\n", "1", "'v' needs 3 coordinates (optionally w, or r g b), found 2 values"},
        {"vertex_five_values.obj", "v 1 2 3 4 5\n", "1", "'v' needs 3 coordinates (optionally w, or r g b), found 5 values"},
        {"vertex_nan.obj", "v 0 0 0\nv 1 nan 2\n", "2", "non-finite y coordinate of vertex 2: 'nan'"},
        {"vertex_word.obj", "v 0 zero 0\n", "1", "expected a number for the y coordinate of vertex 1, found 'zero'"},
        {"index_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "4", "vertex index 0 in '0': OBJ indices start at 1"},
        {"index_out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "4", "vertex index '4' is out of range (3 vertices in the file)"},
        {"relative_before_first.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n", "3", "relative vertex index '-3' reaches before the first vertex (2 defined so far)"},
        {"face_two_vertices.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", "3", "a face needs at least 3 vertices, found 2"},
        {"face_mixed_forms.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2 3\n", "5", "face mixes vertex reference forms 'v/t' and 'v'"},
        {"face_four_components.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n", "4", "malformed vertex reference '1/1/1/1' (more than v/t/n)"},
        {"face_trailing_slash.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2/ 3/\n", "4", "malformed vertex reference '1/'"},
        {"face_word.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 b 3\n", "4", "expected an integer vertex index in 'b', found 'b'"},
        {"texture_index_out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/5 2/1 3/1\n", "5", "texture coordinate index '5' is out of range (1 texture coordinate in the file)"},
        {"vt_one_value.obj", "vt 0.5\n", "1", "'vt' needs 2 or 3 values (OpenMesh's reader rejects 1), found 1"},
        {"free_form.obj", "v 0 0 0\ncurv 0 1 1 1\n", "2", "free-form geometry statement 'curv' is not supported"},
        {"continuation.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\\n3\n", "4", "line continuations ('\\' at the end of a line) are not supported"},
        {"call.obj", "call other.obj\n", "1", "command statement 'call' is not supported"},
        {"nul_byte.obj", std::string("v 0 0 0\n\0", 9), "2", "NUL byte at byte 8"},
        {"vertical_tab.obj", "v 0 0 0\n\x0bv 1 0 0\n", "2", "control character 0x0b at byte 8 (text files may contain tab, LF and CR only)"},
        // ---- PLY header ----
        {"no_magic.ply", "plx\nformat ascii 1.0\nend_header\n", "1", "expected the PLY magic line 'ply', found 'plx'"},
        {"format_not_second.ply", "ply\ncomment first\nformat ascii 1.0\n", "2", "expected 'format ascii|binary_little_endian|binary_big_endian 1.0' as the second line"},
        {"bad_version.ply", "ply\nformat ascii 2.0\nend_header\n", "2", "unsupported PLY version '2.0' (only 1.0)"},
        {"bad_encoding.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", "2", "unknown PLY format 'binary_middle_endian'"},
        {"property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n", "3", "property before any element"},
        {"unknown_type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n", "4", "unknown type 'float128'"},
        {"unknown_keyword.ply", "ply\nformat ascii 1.0\nelements vertex 1\nend_header\n", "3", "unknown PLY header keyword 'elements'"},
        {"no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 0\n", "4", "unexpected end of file: the header has no end_header"},
        {"negative_element_count.ply", "ply\nformat ascii 1.0\nelement vertex -1\nend_header\n", "3", "negative count of element 'vertex' '-1'"},
        {"duplicate_element.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nelement vertex 0\nend_header\n", "5", "duplicate element 'vertex'"},
        {"no_z.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n", "3", "element 'vertex' has no 'z' property"},
        {"no_vertex_element.ply", "ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n", "5", "the header declares no 'vertex' element"},
        {"integer_coordinates.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty int x\nproperty float y\nproperty float z\nend_header\n0 0 0\n", "4", "property 'x' of element 'vertex' must be float or double"},
        {"count_type_uint.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nelement face 0\nproperty list uint int vertex_indices\nend_header\n", "8", "list count type 'uint' is not supported by OpenMesh's reader"},
        {"indices_not_first.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nelement face 0\nproperty uchar red\nproperty list uchar int vertex_indices\nend_header\n", "8", "the first property of 'face' must be the list vertex_indices"},
        {"texcoord_list.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nelement face 0\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\nend_header\n", "9", "OpenMesh's reader can read no list in 'face' but vertex_indices"},
        {"list_in_vertex.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nproperty list uchar int ring\nend_header\n", "7", "OpenMesh's reader can skip lists only in 'face'"},
        {"double_colour.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nproperty double red\nend_header\n", "7", "must be an integer type or float (OpenMesh misreads double colours)"},
        {"obj_info_keyword.ply", "ply\nformat ascii 1.0\nobj_info see element count\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n", "3", "obj_info containing the keyword 'element'"},
        {"element_without_properties.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nelement junk 4000000000\nend_header\n", "7", "element 'junk' has a count but no properties"},
        {"control_in_header.ply", "ply\nformat ascii 1.0\ncomment bell\x07\nend_header\n", "3", "control character 0x07 at byte 33 (text may contain tab, LF and CR only)"},
        // ---- PLY ASCII body ----
        {"missing_value.ply", ply_ascii_header + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "11", "vertex 1 ends before its property 'z' (2 values on the line)"},
        {"extra_value.ply", ply_ascii_header + "0 0 0 7\n1 0 0\n0 1 0\n3 0 1 2\n", "10", "vertex 0 has 1 extra value '7'"},
        {"index_out_of_range.ply", ply_ascii_header + tri_off_body + "3 0 1 3\n", "13", "vertex index '3' of face 0 is out of range (3 vertices)"},
        {"face_two_vertices.ply", ply_ascii_header + tri_off_body + "2 0 1\n", "13", "face 0 has 2 vertices, at least 3 needed"},
        {"count_out_of_range.ply", ply_ascii_header + tri_off_body + "300 0 1 2\n", "13", "the count of list 'vertex_indices' of face 0 '300' is out of the range of uchar"},
        {"list_short.ply", ply_ascii_header + tri_off_body + "4 0 1 2\n", "13", "face 0 lists 3 of the 4 values of its list 'vertex_indices'"},
        {"nan.ply", ply_ascii_header + "nan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "10", "non-finite x coordinate of vertex 0: 'nan'"},
        {"truncated.ply", ply_ascii_header + "0 0 0\n1 0 0\n", "12", "unexpected end of file: 2 of 3 'vertex' elements read"},
        {"trailing.ply", ply_ascii_header + tri_off_body + "3 0 1 2\n3 0 1 2\n", "14", "trailing content '3' after the last element"},
        // ---- PLY binary body ----
        {"binary_truncated.ply", H + ply_le_vertices() + ply_le_face(3, {0, 1, 2}).substr(0, 9), "byte " + std::to_string(h + 45),
         "unexpected end of file: the list property 'vertex_indices' of face 0 needs 12 bytes at byte " + std::to_string(h + 37)},
        {"binary_no_faces.ply", H + ply_le_vertices(), "byte " + std::to_string(h + 36), "unexpected end of file: the count of property 'vertex_indices' of face 0 needs 1 byte"},
        {"binary_trailing.ply", H + ply_le_vertices() + ply_le_face(3, {0, 1, 2}) + "xyz", "byte " + std::to_string(h + 49), "3 trailing bytes after the last element"},
        {"binary_index_out_of_range.ply", H + ply_le_vertices() + ply_le_face(3, {0, 7, 2}), "byte " + std::to_string(h + 41), "vertex index 7 of face 0 is out of range (3 vertices)"},
        {"binary_two_vertices.ply", H + ply_le_vertices() + ply_le_face(2, {0, 1}), "byte " + std::to_string(h + 36), "face 0 has 2 vertices, at least 3 needed"},
        {"binary_nan.ply", H + f32(0) + f32(std::numeric_limits<float>::quiet_NaN()) + ply_le_vertices().substr(8) + ply_le_face(3, {0, 1, 2}),
         "byte " + std::to_string(h + 4), "non-finite y coordinate of vertex 0"},
        {"binary_negative_count.ply", ply_be_int_header + be32(0xFFFFFFFFu), "byte " + std::to_string(ply_be_int_header.size()),
         "negative count -1 of the list property 'vertex_indices' of face 0"},
        {"binary_end_header_spaces.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header \n", "7", "in a binary PLY, end_header must be alone on its line"},
        // ---- STL binary ----
        {"too_short.stl", std::string(50, 'x'), "byte 50", "truncated binary STL: the header and triangle count need 84 bytes, the file has 50"},
        {"truncated.stl", stl_header(2) + stl_record(tri), "byte 134", "truncated binary STL: 2 triangles need 184 bytes, the file has 134"},
        {"trailing.stl", stl_header(1) + stl_record(tri) + std::string(10, '\0'), "byte 134", "10 trailing bytes after the 1 triangles the header declares"},
        {"nan_vertex.stl", [] {
             float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
             v[4] = std::numeric_limits<float>::infinity();
             return stl_header(1) + stl_record(v);
         }(), "byte 112", "non-finite coordinate of vertex 1 of triangle 0"},
        {"solid_but_binary.stl", "solid " + std::string(74, '\0') + le32(3) + stl_record(tri), "byte 134",
         "truncated binary STL: 3 triangles need 234 bytes, the file has 134 (it starts with 'solid' but is not a valid ASCII STL: read as binary)"},
        // ---- STL ASCII ----
        {"no_endsolid.stl", "solid t\n" + stl_facet, "9", "unexpected end of file: expected 'facet normal' or 'endsolid'"},
        {"two_vertices.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid t\n", "6", "expected 'vertex x y z' (3rd of 3), found 'endloop'"},
        {"four_vertices.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n", "7", "expected 'endloop' after 3 vertices, found 'vertex 0 1 0'"},
        {"blank_in_loop.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n", "5", "blank line inside 'outer loop'"},
        {"outer_in_name.stl", "solid outer_shell\n" + stl_facet + "endsolid outer_shell\n", "1", "a solid name containing 'outer'"},
        {"mixed_case_outer.stl", "solid t\nfacet normal 0 0 1\nOuter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n", "3", "'outer' spelt 'Outer': OpenMesh's reader recognises only 'outer' and 'OUTER'"},
        {"vertex_word.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 x\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n", "4", "expected a number for the z coordinate of vertex 0 of facet 0, found 'x'"},
        {"vertex_inf.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex inf 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n", "5", "non-finite x coordinate of vertex 1 of facet 0: 'inf'"},
        {"form_feed.stl", "solid t\n\x0c" + stl_facet + "endsolid t\n", "2", "control character 0x0c at byte 8"},
        {"facet_without_normal.stl", "solid t\nfacet 0 0 1\n", "2", "expected 'facet normal ni nj nk'"},
        {"missing_outer_loop.stl", "solid t\nfacet normal 0 0 1\nvertex 0 0 0\n", "3", "expected 'outer loop', found 'vertex 0 0 0'"},
        {"garbage_after_endsolid.stl", "solid t\n" + stl_facet + "endsolid t\nhello\n", "10", "expected 'solid', found 'hello'"},
        // ---- no position ----
        {"empty.off", "", "", "the file is empty"},
        {"empty.stl", "", "", "the file is empty"},
        {"unknown_format.mesh", "hello\n", "", "unknown mesh format: the extension is none of .off .obj .ply .stl and the content is not recognised"},
    };
}

} // namespace

TEST_CASE("meshio: malformed files throw MeshError with the exact position", "[meshio]")
{
    TempDir dir;
    const auto all = cases();
    CHECK(all.size() >= 30);
    for (const Case& c : all) {
        const std::string path = dir.write(c.file, c.content);
        const std::string prefix = path + (c.where.empty() ? ": " : ":" + c.where + ": ");
        CAPTURE(c.file, c.content.size());
        // Path API: throws, leaves the target untouched.
        TriangleMesh<double> mesh;
        mesh.vertices = {{7, 7, 7}};
        std::string what;
        try {
            mesh = read_mesh(path);
        } catch (const MeshError& e) {
            what = e.what();
        }
        CAPTURE(what);
        CHECK(starts_with(what, prefix));
        CHECK(contains(what, c.fragment));
        CHECK(mesh.vertices.size() == 1);
        CHECK(mesh.triangles.empty());
        // Stream API: the same message under the stream's name (when the extension names a format).
        if (const auto format = format_from_extension(c.file)) {
            std::istringstream in(c.content, std::ios::binary);
            std::string stream_what;
            try {
                mesh = read_mesh(in, *format, "stream");
            } catch (const MeshError& e) {
                stream_what = e.what();
            }
            CHECK(stream_what == "stream" + what.substr(path.size()));
        }
    }
}

TEST_CASE("meshio: missing files and directories are reported without a position", "[meshio]")
{
    TempDir dir;
    const std::string missing = dir.path("no_such_mesh.off");
    CHECK(error_of(missing) == missing + ": cannot open: no such file");
    const std::string sub = dir.path("a_directory.off");
    fs::create_directories(sub);
    CHECK(error_of(sub) == sub + ": is a directory, not a mesh file");
    CHECK(error_of("") == ": cannot open: no such file");
}

TEST_CASE("meshio: a malformed line is reported wherever it is in a large file", "[meshio]")
{
    // 10000 good vertices, then a bad one: the line number counts every line.
    std::string off = "OFF\n10001 0 0\n";
    for (int i = 0; i < 10000; ++i) off += "0.5 0.25 1\n";
    off += "0.5 0.25\n";
    TempDir dir;
    const std::string path = dir.write("big.off", off);
    CHECK(error_of(path) == path + ":10003: vertex 10000 has 2 values, expected 3 coordinates");
}
