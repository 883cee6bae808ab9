#include "harness/cli.h"

int main(int argc, char** argv) { return randcuts::run_cli(argc, argv); }
