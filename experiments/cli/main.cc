#include "slung_main.h"

int main(int argc, char** argv) { return slung::experiments::SlungMain(argc, argv); }
