#include "chain_21.inc"
