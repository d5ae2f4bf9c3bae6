// Anchors the library so it builds before the first real source lands.
#include "specvla/sw/interfaces.hpp"
