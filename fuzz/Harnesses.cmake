# The fuzz harnesses (fuzz/fuzz_<name>.cpp, corpus in fuzz/corpus/<name>/, dictionary in
# fuzz/dict/<name>.dict) and the engine library each one links. fuzz/CMakeLists.txt builds
# them for libFuzzer; tests/fuzz/CMakeLists.txt builds them as corpus replay tests.
set(RTGI_FUZZ_HARNESSES obj mtl 3ds md2 scene script refcache)
set(RTGI_FUZZ_LIBS_obj rtgi_model)
set(RTGI_FUZZ_LIBS_mtl rtgi_model)
set(RTGI_FUZZ_LIBS_3ds rtgi_model)
set(RTGI_FUZZ_LIBS_md2 rtgi_model)
set(RTGI_FUZZ_LIBS_scene rtgi_scene rtgi_ao)
set(RTGI_FUZZ_LIBS_script rtgi_app)
set(RTGI_FUZZ_LIBS_refcache rtgi_reference)
