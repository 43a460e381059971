<?xml version="1.0" encoding="UTF-8" ?>
<case><casedef><constantsdef><gravity x="0" y="0" z="-9.81"/><rhop0 value="1000"/><hswl value="0" auto="true"/><gamma value="7"/><speedsystem value="0" auto="true"/><coefsound value="20"/><speedsound value="0" auto="true"/><coefh value="1.0"/><cflnumber value="0.2"/></constantsdef>
<mkconfig boundcount="240" fluidcount="9"/><geometry><definition dp="0.05"><pointmin x="-0.5" y="0" z="-0.5"/><pointmax x="1.5" y="0" z="1.5"/></definition>
<commands><mainlist><setdrawmode mode="face"/><setmkbound mk="0"/><drawfilestl file="hexa.stl" autofill="true"/></mainlist></commands></geometry></casedef><execution><parameters/></execution></case>
