#include "chain_32.inc"
