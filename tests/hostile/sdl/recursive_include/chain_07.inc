#include "chain_08.inc"
