<?xml version="1.0"?>
<!-- An OASIS XML catalog that points the XML namespace schema imported by xtce-1.2.xsd at the copy
     beside it, so that validating an XTCE export needs no network (the command is in
     docs/xtce-validation.md). Relative uri values resolve against this file's directory. -->
<catalog xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
  <system systemId="http://www.w3.org/2001/03/xml.xsd" uri="xml.xsd"/>
  <uri name="http://www.w3.org/2001/03/xml.xsd" uri="xml.xsd"/>
</catalog>
