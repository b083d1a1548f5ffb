# The CLI's argument parsers (cli/cli_io.cpp): points and point lists.
loong_add_test(cli_io_test SOURCES cli_io_test.cpp LIBS loong_cli_io LABELS cli)
