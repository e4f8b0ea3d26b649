#include "chain_01.inc"
