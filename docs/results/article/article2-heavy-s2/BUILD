81b4c9e
