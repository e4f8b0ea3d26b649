#include "chain_23.inc"
