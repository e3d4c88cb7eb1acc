# One row of the detector's class list: camera label value -> object name and class.
uint32 label
string name
string object_class
