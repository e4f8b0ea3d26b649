#include "chain_33.inc"
