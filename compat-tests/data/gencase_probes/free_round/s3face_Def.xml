<?xml version="1.0" encoding="UTF-8" ?>
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="10" auto="false" />
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.5">
                <pointref x="0" y="0" z="0" />
                <pointmin x="-3" y="-3" z="-3" /><pointmax x="3" y="3" z="3" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
<setdrawmode mode="face" /><setmkbound mk="0" /><setfrdrawmode auto="true" /><drawsphere radius="1.1"><point x="0" y="0" z="0" /></drawsphere>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="TimeMax" value="0.001" />
            <parameter key="TimeOut" value="0.001" />
        </parameters>
    </execution>
</case>
