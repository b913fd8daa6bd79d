// Must NOT link: the firmware examples are linked with every global operator new
// wrapped to an undefined symbol, so a heap allocation is a link error. Two
// forms are used here (scalar new of an object, nothrow array new).
#include <cstddef>
#include <new>

struct Window {
    float samples[16];
};

volatile std::size_t g_count = 8;
Window* volatile g_window = nullptr;

int main() {
    g_window = new Window{};
    float* scratch = new (std::nothrow) float[g_count];
    return g_window->samples[0] != 0.0f || scratch == nullptr;
}
