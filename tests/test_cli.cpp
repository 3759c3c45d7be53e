// The omnicaster binary end to end: outputs, exit codes and one-line errors.
#include <gtest/gtest.h>
int main_placeholder();
