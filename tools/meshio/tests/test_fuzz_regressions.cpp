// tools/meshio/tests/test_fuzz_regressions.cpp — every input that once broke the mesh readers'
// contract (fuzz/mesh_reader_fuzz.cpp: only MeshError, never a crash, another exception, UB, a
// hang, or a file the validator accepts and OpenMesh reads differently), kept as
// fuzz/regressions/mesh/<name> and here, literally, as a named test. Layout of the files: byte 0
// = format (0 OFF, 1 OBJ, 2 PLY, 3 STL), then the file.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "meshio_test_support.hpp"

using namespace meshio_test;
using rayproof::meshio::parse_mesh;

namespace {

std::string regression_file(const std::string& name)
{
    return read_file(std::string(RAYPROOF_FUZZ_MESH_DIR) + "/regressions/mesh/" + name);
}

// The fuzz target's decoding: the MeshError message for the input, or "" if it loads.
std::string run(const std::string& input)
{
    const auto format = static_cast<Format>(static_cast<unsigned char>(input.at(0)) % 4);
    try {
        (void)parse_mesh(std::string_view(input).substr(1), format, "fuzz");
    } catch (const MeshError& e) {
        // The cross-check's messages (OpenMesh read a validated file differently) begin so.
        const std::string cross = std::string("OpenMesh's ") + rayproof::meshio::format_name(format) + " reader";
        if (e.message().rfind(cross, 0) == 0) return "CROSS-CHECK FAILED: " + std::string(e.what());
        return e.what();
    }
    return "";
}

// The literal input equals the checked-in file, and gives the expected message.
void check(const std::string& name, const std::string& input, const std::string& expected)
{
    CAPTURE(name);
    CHECK(regression_file(name) == input);
    CHECK(run(input) == expected);
}

} // namespace

TEST_CASE("fuzz regression: obj_vertical_tab_vertex", "[meshio][regression]")
{
    // OpenMesh's OBJ reader skips a line that starts with a vertical tab (isspace after its
    // trim), the validator read the vertex: 3 vertices against 4. Now: no control characters.
    check("obj_vertical_tab_vertex", std::string("\x01") + "v 0 0 0\nv 1 0 0\nv 0 1 0\n\x0bv 1 1 1\nf 1 2 3\n",
          "fuzz:4: control character 0x0b at byte 24 (text files may contain tab, LF and CR only)");
}

TEST_CASE("fuzz regression: obj_form_feed_face", "[meshio][regression]")
{
    // The same with a form feed before a face: OpenMesh lost the face.
    check("obj_form_feed_face", std::string("\x01") + "v 0 0 0\nv 1 0 0\nv 0 1 0\n\x0c" "f 1 2 3\n",
          "fuzz:4: control character 0x0c at byte 24 (text files may contain tab, LF and CR only)");
}

TEST_CASE("fuzz regression: obj_vt_beyond_float", "[meshio][regression]")
{
    // OpenMesh parses 'vt' into float and rejects the whole file when that fails.
    check("obj_vt_beyond_float", std::string("\x01") + "v 0 0 0\nvt 1e39 0\n",
          "fuzz:2: the texture coordinate '1e39' is outside the float range (OpenMesh reads it as float)");
}

TEST_CASE("fuzz regression: ply_binary_space_before_end_header", "[meshio][regression]")
{
    // OpenMesh seeks 12 bytes past the end of the last word before "end_header" instead of
    // looking for the end of the end_header line: a trailing space (or a comment, or a blank
    // line) there shifted its binary data by one byte.
    const std::string name = "ply_binary_space_before_end_header";
    const std::string input = regression_file(name);
    REQUIRE(input.size() == 1 + 171 + 36 + 13);
    CHECK(input.substr(0, 30) == std::string("\x02") + "ply\nformat binary_little_endi");
    CHECK(input.find("property float z \n") != std::string::npos);
    CHECK(input.find("vertex_indices \nend_header\n") != std::string::npos);
    CHECK(run(input) == "fuzz:9: OpenMesh's reader would start the binary data at byte 170, not 171: the line "
                        "before end_header must end right after its last word (no comment, blank line or "
                        "trailing space there)");
    // Without the trailing spaces it loads.
    std::string fixed = input;
    fixed.erase(fixed.find("z \n") + 1, 1);
    fixed.erase(fixed.find("indices \n") + 7, 1);
    CHECK(run(fixed) == "");
}

TEST_CASE("fuzz regression: a comment just before end_header in a binary PLY", "[meshio][regression]")
{
    // Found reading OpenMesh's header code after the previous finding: after a comment (read
    // with getline) it stands at the start of the end_header line and seeks one byte too far.
    const std::string body(36 + 13, '\0');
    const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
                             "property float y\nproperty float z\ncomment last\nend_header\n";
    CHECK(starts_with(run(std::string("\x02") + head), "fuzz:8: OpenMesh's reader would start the binary data at byte"));
    // With CR LF line ends OpenMesh's arithmetic happens to land right: accepted.
    std::string crlf;
    for (char c : head) {
        if (c == '\n') crlf += '\r';
        crlf += c;
    }
    CHECK(run(std::string("\x02") + crlf) == "");
}

TEST_CASE("fuzz regression: harness_please_report_it", "[meshio][regression]")
{
    // A finding in the fuzz target itself: it took any message containing the cross-check's
    // "please report it" for a cross-check failure, and the fuzzer wrote those words into a
    // file, which the validator quoted. The harness now looks at how the message begins.
    check("harness_please_report_it", std::string("\x02") + "please report it\n",
          "fuzz:1: expected the PLY magic line 'ply', found 'please report it'");
}

TEST_CASE("fuzz regression: every file of fuzz/regressions/mesh only ever throws MeshError", "[meshio][regression]")
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(std::string(RAYPROOF_FUZZ_MESH_DIR) + "/regressions/mesh"))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    REQUIRE(!names.empty());
    for (const std::string& n : names) {
        CAPTURE(n);
        const std::string m = run(regression_file(n));
        CHECK(!starts_with(m, "CROSS-CHECK FAILED"));
    }
}
