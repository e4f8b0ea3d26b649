#include "chain_18.inc"
