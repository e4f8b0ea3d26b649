#include "chain_14.inc"
