# make test builds the suite a second time with NSC_SANITIZE=ON; any report fails the test
# (halt_on_error and abort_on_error are set by tests/CMakeLists.txt through the environment).
if(NSC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
