// The one source of ramo_test_pch (tests/CMakeLists.txt): a target needs a source to build
// the precompiled header that every test executable reuses. Nothing else lives here.
