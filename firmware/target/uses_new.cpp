// Must NOT link: the firmware link options make global operator new undefined.
int* volatile g_pointer;
int main() {
    g_pointer = new int(1);
    return *g_pointer - 1;
}
