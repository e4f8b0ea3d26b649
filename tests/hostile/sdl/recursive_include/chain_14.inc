#include "chain_15.inc"
