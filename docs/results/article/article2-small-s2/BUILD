96d83ee
