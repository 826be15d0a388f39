# Tori (quartic roots) and the polynomial root finder.
list(APPEND RAYPROOF_HEADERS
)
