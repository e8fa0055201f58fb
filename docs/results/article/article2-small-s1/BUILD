fa927ce
