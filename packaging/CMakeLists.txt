# Install rules and CPack (.deb) configuration.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ DESTINATION share/rollerrig)
