// The program of the room link checks (experiments/CMakeLists.txt): it calls
// nothing; linking one room's whole archive with only the rooms below it is
// the check.
int main() { return 0; }
