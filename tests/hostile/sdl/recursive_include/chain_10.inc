#include "chain_11.inc"
