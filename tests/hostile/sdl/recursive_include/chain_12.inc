#include "chain_13.inc"
