// tools/meshio/src/obj_reader.cpp — the OBJ validator (Wavefront OBJ, polygonal subset).
//
// Accepted statements, one per line ('#' starts a comment anywhere; blank lines anywhere):
//   v x y z [w] | v x y z r g b     vertex (w and the colour are checked and ignored)
//   vt u v [w]                      texture coordinate (OpenMesh's reader rejects "vt u")
//   vn x y z                        normal
//   f r1 r2 r3 ...                  face, >= 3 references of one form: v, v/t, v//n or v/t/n
//   l r1 r2 ... | p r1 ...          lines and points: references checked, geometry ignored
//   o g s mg usemtl mtllib lod bevel c_interp d_interp shadow_obj trace_obj maplib usemap
//                                   grouping and display statements: ignored
// Indices start at 1; negative indices count back from the last element defined before the
// line; positive ones may refer to any element of the file (as OpenMesh resolves them).
// Rejected with a reason: free-form geometry (vp, cstype, curv, surf, ...), call/csh, line
// continuations, unknown statements, index 0, out-of-range indices, non-finite numbers.
//
// OpenMesh gets the file with comments cut and mtllib lines blanked: its reader would open the
// named material file relative to the working directory.
#include <cmath>
#include <string>
#include <vector>

#include "parsed_mesh.hpp"
#include "text.hpp"
#include "values.hpp"

namespace rayproof::meshio::detail {

namespace {

bool one_of(std::string_view k, std::initializer_list<std::string_view> words)
{
    for (std::string_view w : words)
        if (k == w) return true;
    return false;
}

struct Counts {
    std::uint64_t v = 0, vt = 0, vn = 0;
};

// The form of a reference: which of v, t, n it has (v always).
struct RefForm {
    bool t = false, n = false;
    bool operator==(const RefForm& o) const { return t == o.t && n == o.n; }
};

// "1 vertex", "3 vertices", "2 texture coordinates", "1 normal".
std::string count_of(std::uint64_t n, const char* what)
{
    const std::string w(what);
    if (n == 1) return "1 " + w;
    return std::to_string(n) + " " + (w == "vertex" ? std::string("vertices") : w + "s");
}

const char* form_name(RefForm f)
{
    if (f.t && f.n) return "v/t/n";
    if (f.t) return "v/t";
    if (f.n) return "v//n";
    return "v";
}

class ObjParser {
public:
    ObjParser(std::string_view content, const std::string& name) : content_(content), name_(name) {}

    ParsedMesh run()
    {
        count_elements();
        out_.openmesh_extension = ".obj";
        out_.face_filter = OpenMeshFaceFilter::obj_unique;
        out_.vertices.reserve(plausible_count(total_.v, content_.size(), 8));
        out_.vertices_f.reserve(plausible_count(total_.v, content_.size(), 8));
        out_.vertex_where.reserve(plausible_count(total_.v, content_.size(), 8));
        out_.openmesh_input.reserve(content_.size() + 1);
        LineReader lines(content_);
        Line line;
        while (lines.next(line)) statement(line);
        return std::move(out_);
    }

private:
    // Pass 1: how many v, vt, vn statements the file has (positive indices may refer forward).
    void count_elements()
    {
        LineReader lines(content_);
        Line line;
        std::vector<std::string_view> tok;
        while (lines.next(line)) {
            split_tokens(strip_comment(line.text), tok);
            if (tok.empty()) continue;
            if (tok[0] == "v") ++total_.v;
            else if (tok[0] == "vt") ++total_.vt;
            else if (tok[0] == "vn") ++total_.vn;
        }
    }

    [[noreturn]] void fail(const std::string& message) const { throw MeshError::at_line(name_, ln_, message); }

    void statement(const Line& line)
    {
        ln_ = line.number;
        const std::string_view text = strip_comment(line.text);
        split_tokens(text, tok_);
        if (!tok_.empty() && tok_.back().back() == '\\')
            fail("line continuations ('\\' at the end of a line) are not supported");
        if (tok_.empty()) {
            out_.openmesh_input += '\n';
            return;
        }
        const std::string_view k = tok_[0];
        const std::size_t nargs = tok_.size() - 1;
        bool blank_for_openmesh = false;
        if (k == "v") {
            if (!(nargs == 3 || nargs == 4 || nargs == 6))
                fail("'v' needs 3 coordinates (optionally w, or r g b), found " + std::to_string(nargs) + " value" +
                     (nargs == 1 ? "" : "s"));
            std::array<float, 3> f{};
            const Vec3<double> v = vertex_value(&tok_[1], f, name_, ln_, seen_.v + 1);
            for (std::size_t i = 4; i <= nargs; ++i)
                real_value(tok_[i], name_, ln_, (nargs == 4 ? "w of vertex " : "colour of vertex ") + std::to_string(seen_.v + 1));
            out_.add_vertex(v, f, {true, ln_});
            ++seen_.v;
        } else if (k == "vt") {
            if (nargs < 2 || nargs > 3)
                fail("'vt' needs 2 or 3 values (OpenMesh's reader rejects 1), found " + std::to_string(nargs));
            for (std::size_t i = 1; i <= nargs; ++i) float_value(tok_[i], "texture coordinate");
            ++seen_.vt;
        } else if (k == "vn") {
            if (nargs != 3) fail("'vn' needs 3 values, found " + std::to_string(nargs));
            for (std::size_t i = 1; i <= nargs; ++i) float_value(tok_[i], "normal component");
            ++seen_.vn;
        } else if (k == "f") {
            face(nargs);
        } else if (k == "l" || k == "p") {
            const std::size_t need = k == "l" ? 2 : 1;
            if (nargs < need) fail("'" + std::string(k) + "' needs at least " + std::to_string(need) + " references");
            for (std::size_t i = 1; i <= nargs; ++i) reference(tok_[i], /*allow_n=*/false);
        } else if (one_of(k, {"o", "g", "s", "mg", "usemtl", "mtllib", "lod", "bevel", "c_interp", "d_interp",
                              "shadow_obj", "trace_obj", "maplib", "usemap"})) {
            blank_for_openmesh = k == "mtllib";
        } else if (one_of(k, {"vp", "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole",
                              "scrv", "sp", "end", "con", "ctech", "stech"})) {
            fail("free-form geometry statement " + quote(k) + " is not supported");
        } else if (k == "call" || k == "csh") {
            fail("command statement " + quote(k) + " is not supported");
        } else {
            fail("unknown OBJ statement " + quote(k));
        }
        if (!blank_for_openmesh) out_.openmesh_input.append(text);
        out_.openmesh_input += '\n';
    }

    // A real that OpenMesh parses into float (it rejects the whole file when a 'vt' fails).
    void float_value(std::string_view t, const std::string& what)
    {
        real_value(t, name_, ln_, what);
        if (!std::isfinite(decimal_to_float(t)))
            fail("the " + what + " " + quote(t) + " is outside the float range (OpenMesh reads it as float)");
    }

    // One vertex reference; returns the 0-based vertex index and sets form.
    std::uint32_t reference(std::string_view r, bool allow_n, RefForm* form = nullptr)
    {
        std::string_view part[3];
        std::size_t parts = 0;
        std::size_t start = 0;
        for (;;) {
            const std::size_t slash = r.find('/', start);
            if (parts == 3) fail("malformed vertex reference " + quote(r) + " (more than v/t/n)");
            part[parts++] = r.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
            if (slash == std::string_view::npos) break;
            start = slash + 1;
        }
        RefForm f;
        if (parts == 1) {
        } else if (parts == 2 && !part[1].empty()) {
            f.t = true;
        } else if (parts == 3 && !part[2].empty()) {
            f.t = !part[1].empty();
            f.n = true;
        } else {
            fail("malformed vertex reference " + quote(r));
        }
        if (f.n && !allow_n) fail("vertex reference " + quote(r) + " with a normal is not allowed in " + quote(tok_[0]));
        const std::uint32_t v = resolve(part[0], r, total_.v, seen_.v, "vertex");
        if (f.t) resolve(part[1], r, total_.vt, seen_.vt, "texture coordinate");
        if (f.n) resolve(part[2], r, total_.vn, seen_.vn, "normal");
        if (form) *form = f;
        return v;
    }

    // An OBJ index (1-based, or negative relative to the `seen` elements so far) to 0-based.
    std::uint32_t resolve(std::string_view t, std::string_view ref, std::uint64_t total, std::uint64_t seen,
                          const char* what)
    {
        const std::string w(what);
        if (!is_integer_token(t)) fail("expected an integer " + w + " index in " + quote(ref) + ", found " + quote(t));
        const auto i = integer_value(t, -static_cast<std::int64_t>(0xFFFFFFFFu), static_cast<std::int64_t>(0xFFFFFFFFu));
        if (!i) fail(w + " index " + quote(t) + " is out of range (" + count_of(total, what) + " in the file)");
        if (*i == 0) fail(w + " index 0 in " + quote(ref) + ": OBJ indices start at 1");
        if (*i > 0) {
            if (static_cast<std::uint64_t>(*i) > total)
                fail(w + " index " + quote(t) + " is out of range (" + count_of(total, what) + " in the file)");
            return static_cast<std::uint32_t>(*i - 1);
        }
        const std::uint64_t back = static_cast<std::uint64_t>(-*i);
        if (back > seen)
            fail("relative " + w + " index " + quote(t) + " reaches before the first " + w + " (" +
                 std::to_string(seen) + " defined so far)");
        return static_cast<std::uint32_t>(seen - back);
    }

    void face(std::size_t nargs)
    {
        if (nargs < 3)
            fail("a face needs at least 3 vertices, found " + std::to_string(nargs));
        RefForm first, form;
        for (std::size_t i = 1; i <= nargs; ++i) {
            const std::uint32_t v = reference(tok_[i], /*allow_n=*/true, &form);
            if (i == 1) first = form;
            else if (!(form == first))
                fail("face mixes vertex reference forms " + quote(form_name(first)) + " and " + quote(form_name(form)));
            out_.face_indices.push_back(v);
        }
        out_.end_face({true, ln_});
    }

    std::string_view content_;
    const std::string& name_;
    ParsedMesh out_;
    Counts total_, seen_;
    std::uint64_t ln_ = 0;
    std::vector<std::string_view> tok_;
};

} // namespace

ParsedMesh parse_obj(std::string_view content, const std::string& name) { return ObjParser(content, name).run(); }

} // namespace rayproof::meshio::detail
