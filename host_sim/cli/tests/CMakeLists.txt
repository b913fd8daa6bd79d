# tests follow
