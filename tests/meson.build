# tests/meson.build -- filled in by the test suite
