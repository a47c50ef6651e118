# Output: VTU/PVD fields, CSV history, JSON summary, progress line.
