#include <fourveo/math/rotor4.h>
