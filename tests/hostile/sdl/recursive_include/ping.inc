#include "pong.inc"
