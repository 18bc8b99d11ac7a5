#include <cstdio>
int main() { std::puts("loopscope"); return 0; }
