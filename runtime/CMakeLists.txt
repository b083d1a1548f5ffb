# Runtime modules: each subfolder (mapping/, corridor/, trajectory/, sim/, ...) is one library
# with its own CMakeLists.txt.
loong_add_module_subdirectories()
