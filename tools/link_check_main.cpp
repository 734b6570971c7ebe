// Links one layer library whole (src/CMakeLists.txt): every symbol its objects
// use must come from the layers below it.
int main() { return 0; }
