# The CLI's argument parsers (cli/cli_io.cpp): points and point lists.
loong_add_test(cli_io_test SOURCES cli_io_test.cpp LIBS loong_cli_io LABELS cli)
# The command's contract (bad arguments: non-zero exit, one message, nothing written) for every
# subcommand, by running the built `loong`.
loong_add_test(cli_contract_test SOURCES cli_contract_test.cpp LABELS cli)
add_dependencies(cli_contract_test loong)
target_compile_definitions(cli_contract_test PRIVATE LOONG_CLI="$<TARGET_FILE:loong>")
