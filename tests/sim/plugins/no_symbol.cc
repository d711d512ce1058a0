// A shared library without the descriptor symbol.
extern "C" __attribute__((visibility("default"))) int not_a_controller() { return 1; }
