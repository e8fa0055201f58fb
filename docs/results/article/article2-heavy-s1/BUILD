ed6be76
