#include "ping.inc"
