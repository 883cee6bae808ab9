#include "harness/cli/cli.h"

int main(int argc, char** argv) { return randcuts::randcuts_main(argc, argv); }
