#include "chain_17.inc"
