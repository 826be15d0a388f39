# Bicubic Bézier patches and the Utah teapot.
list(APPEND RAYPROOF_HEADERS
)
