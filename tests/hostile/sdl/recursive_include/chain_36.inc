#include "chain_37.inc"
