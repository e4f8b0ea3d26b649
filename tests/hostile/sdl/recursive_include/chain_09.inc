#include "chain_10.inc"
