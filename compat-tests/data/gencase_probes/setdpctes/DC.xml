<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 17:17:02">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.1">
                <pointref x="0" y="0" z="0" />
                <pointmin x="0" y="0" z="0" />
                <pointmax x="2" y="2" z="1.3" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setdpctes ctespherenumsides="4" />
                    <setdpctes ctecylindernumsides="8" />
                    <dpctessave />
                    <setdpctes ctespherenumsides="8" ctecylindernumsides="32" />
                    <setmkbound mk="0" />
                    <drawsphere radius="0.37">
                        <point x="0.5" y="0.5" z="0.5" />
                    </drawsphere>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.33">
                        <point x="1.5" y="0.5" z="0.2" />
                        <point x="1.5" y="0.5" z="1.1" />
                    </drawcylinder>
                    <dpctesload />
                    <setmkbound mk="2" />
                    <drawsphere radius="0.37">
                        <point x="0.5" y="1.5" z="0.5" />
                    </drawsphere>
                    <setmkbound mk="3" />
                    <drawcylinder radius="0.33">
                        <point x="1.5" y="1.5" z="0.2" />
                        <point x="1.5" y="1.5" z="1.1" />
                    </drawcylinder>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="TimeMax" value="1" />
            <parameter key="TimeOut" value="0.1" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="1614" nb="1614" nbf="1614" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0.1" y="0.1" z="0.1" />
                    <posmax x="1.8" y="1.9" z="1.1" />
                </positions>
                <fixed count="1614" id="0-1613" mkcount="4" mkvalues="10-13" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="437" />
            <fixed mkbound="1" mk="11" begin="437" count="370" />
            <fixed mkbound="2" mk="12" begin="807" count="437" />
            <fixed mkbound="3" mk="13" begin="1244" count="370" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.1" units_comment="metres (m)" />
            <h value="0.20784609691" units_comment="metres (m)" />
            <b value="0" units_comment="Pascal (Pa)" />
            <massbound value="1" units_comment="kg" />
            <massfluid value="1" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="DC__Actual.vtk" mk="10-13" mkbound="0-3" />
        </vtkout>
    </execution>
</case>
