#include "chain_12.inc"
