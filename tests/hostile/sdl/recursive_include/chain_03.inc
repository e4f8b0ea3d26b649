#include "chain_04.inc"
