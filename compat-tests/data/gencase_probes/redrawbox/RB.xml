<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:59:27">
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
            <definition dp="1">
                <pointref x="0" y="0" z="0" />
                <pointmin x="0" y="0" z="0" />
                <pointmax x="20" y="0" z="10" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="5" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="3" y="0" z="2" />
                        <size x="6" y="0" z="3" />
                    </drawbox>
                    <setmkfluid mk="1" />
                    <redrawbox mkfluid="5">
                        <point x="2" y="-1" z="2" />
                        <size x="5" y="2" z="2" />
                    </redrawbox>
                    <move x="1" y="0" z="0" />
                    <setboxlimitmode mode="full" />
                    <setmkfluid mk="2" />
                    <redrawbox mkfluid="5">
                        <point x="2.4" y="-1" z="2.6" />
                        <size x="5" y="2" z="2" />
                    </redrawbox>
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
        <particles np="28" nb="0" nbf="0" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="3" y="0" z="2" />
                    <posmax x="9" y="0" z="5" />
                </positions>
                <fluid count="28" id="0-27" mkcount="3" mkvalues="2-3,6" />
            </_summary>
            <fluid mkfluid="1" mk="2" begin="0" count="4" />
            <fluid mkfluid="2" mk="3" begin="4" count="4" />
            <fluid mkfluid="5" mk="6" begin="8" count="20" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="1" units_comment="metres (m)" />
            <h value="1.6970562748" units_comment="metres (m)" />
            <b value="1681714.2857" units_comment="Pascal (Pa)" />
            <massbound value="1000" units_comment="kg" />
            <massfluid value="1000" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1" />
    </execution>
</case>
