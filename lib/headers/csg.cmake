# CSG trees over solids that report their entry/exit intervals.
list(APPEND RAYPROOF_HEADERS
  rayproof/csg/combine.hpp
  rayproof/csg/intersect.hpp
  rayproof/csg/primitive_spans.hpp
  rayproof/csg/span.hpp
  rayproof/csg/tree.hpp
)
