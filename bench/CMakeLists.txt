# Benchmarks (Release builds give the numbers quoted in notes): one subfolder per module.
loong_add_module_subdirectories()
