#fopen F "/dev/zero" read
#read (F, X)
