#include "chain_24.inc"
