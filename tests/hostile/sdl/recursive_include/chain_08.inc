#include "chain_09.inc"
