#include "chain_02.inc"
