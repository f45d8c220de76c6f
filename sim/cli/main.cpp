#include "sim/cli/cli.hpp"

int main(int argc, char** argv) { return pushbelt::cli_main(argc, argv); }
