# Each example runs under CTest and must keep producing the output it documents.
