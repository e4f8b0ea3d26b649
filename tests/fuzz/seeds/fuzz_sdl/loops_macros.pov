#declare A = array[10];
#for (I, 0, 9) #declare A[I] = I * 2; #end
#macro M(N) #if (N > 0) M(N - 1) #end #end
M(20)
#declare I = 0;
#while (I < 1e9) #declare I = I + 1; #end
